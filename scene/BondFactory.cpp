#include "scene/BondFactory.hpp"

#include "scene/Scene.hpp"
#include "scene/PlanarDistance.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <vector>

namespace dsem {
namespace {

double polygonArea(const std::vector<Vec2>& p) {
  double a = 0;
  for (std::size_t k = 0; k < p.size(); ++k) a += cross2(p[k], p[(k + 1) % p.size()]);
  return 0.5 * a;
}

// Area of the intersection of two convex counter-clockwise polygons
// (Sutherland-Hodgman: `subject` clipped by each edge of `clip`).
double convexOverlapArea(const std::vector<Vec2>& clip, std::vector<Vec2> subject) {
  std::vector<Vec2> out;
  for (std::size_t e = 0; e < clip.size() && !subject.empty(); ++e) {
    const Vec2 a = clip[e], b = clip[(e + 1) % clip.size()], ab = b - a;
    out.clear();
    for (std::size_t k = 0; k < subject.size(); ++k) {
      const Vec2& p = subject[k];
      const Vec2& q = subject[(k + 1) % subject.size()];
      const double sp = cross2(ab, p - a), sq = cross2(ab, q - a);
      if (sp >= 0) out.push_back(p);
      if ((sp >= 0) != (sq >= 0)) out.push_back(p + (sp / (sp - sq)) * (q - p));
    }
    subject.swap(out);
  }
  return subject.size() < 3 ? 0.0 : std::max(0.0, polygonArea(subject));
}

}  // namespace

FaceArea faceAreaCentroid(const Shape& s, int face) {
  if (face < 0 || face >= static_cast<int>(s.faces.size())) throw std::out_of_range("faceAreaCentroid: no such face");
  const Face& f = s.faces[face];
  // Fan from the first corner; triangle areas signed along the face normal so the
  // formula holds for any convex polygon.
  FaceArea r;
  Vec3 moment = Vec3::Zero();
  const Vec3& v0 = s.vertices[f.vertices[0]];
  for (std::size_t k = 1; k + 1 < f.vertices.size(); ++k) {
    const Vec3& a = s.vertices[f.vertices[k]];
    const Vec3& b = s.vertices[f.vertices[k + 1]];
    const double t = 0.5 * (a - v0).cross(b - v0).dot(f.normal);
    r.area += t;
    moment += t * (v0 + a + b) / 3.0;
  }
  if (!(r.area > 0)) throw std::invalid_argument("faceAreaCentroid: face has no area");
  r.centroid = moment / r.area;
  return r;
}

int bondSharedFaces(Scene& scene, int body1, int body2, double tolerance) {
  const int nb = static_cast<int>(scene.bodies.size());
  if (body1 < 0 || body1 >= nb || body2 < 0 || body2 >= nb) throw std::out_of_range("bondSharedFaces: no such body");
  if (body1 == body2) throw std::invalid_argument("bondSharedFaces: a body cannot be bonded to itself");
  if (!(tolerance > 0 && tolerance < 1)) throw std::invalid_argument("bondSharedFaces: tolerance must be in (0, 1)");
  const Body& b1 = scene.bodies[body1];
  const Body& b2 = scene.bodies[body2];
  const Shape& s1 = scene.shapes[b1.shape];
  const Shape& s2 = scene.shapes[b2.shape];
  const double reach = s1.sweepRadius + s2.sweepRadius;
  const double size = std::min(s1.boundingRadius(), s2.boundingRadius());

  // Nearest misses, for a message that says what to fix.
  double bestParallel = std::numeric_limits<double>::infinity();
  double bestGap = std::numeric_limits<double>::infinity();
  bool anyGapOk = false;
  struct Candidate {
    int f1 = -1, f2 = -1;
    double overlap = 0;
  } best;

  std::vector<Vec2> poly1, poly2;
  for (int f1 = 0; f1 < static_cast<int>(s1.faces.size()); ++f1) {
    const Vec3 n1 = b1.orientation * s1.faces[f1].normal;
    const Vec3 c1 = b1.position + b1.orientation * faceAreaCentroid(s1, f1).centroid;
    for (int f2 = 0; f2 < static_cast<int>(s2.faces.size()); ++f2) {
      const Vec3 n2 = b2.orientation * s2.faces[f2].normal;
      const double parallel = std::abs(n1.dot(n2) + 1.0);
      bestParallel = std::min(bestParallel, parallel);
      if (parallel > tolerance) continue;
      const Vec3 c2 = b2.position + b2.orientation * faceAreaCentroid(s2, f2).centroid;
      const double gap = std::abs(n1.dot(c2 - c1) - reach);
      bestGap = std::min(bestGap, gap);
      if (gap > tolerance * size) continue;
      anyGapOk = true;
      // Overlap in face 1's plane: (e1, e2, n1) is right-handed, so face 1 is
      // counter-clockwise there and face 2 (counter-clockwise seen along n2 ~ -n1)
      // is clockwise: reverse it.
      const Vec3 e1 = n1.unitOrthogonal(), e2 = n1.cross(e1);
      poly1.clear();
      for (int v : s1.faces[f1].vertices) {
        const Vec3 p = b1.position + b1.orientation * s1.vertices[v] - c1;
        poly1.emplace_back(p.dot(e1), p.dot(e2));
      }
      poly2.clear();
      const auto& fv2 = s2.faces[f2].vertices;
      for (auto it = fv2.rbegin(); it != fv2.rend(); ++it) {
        const Vec3 p = b2.position + b2.orientation * s2.vertices[*it] - c1;
        poly2.emplace_back(p.dot(e1), p.dot(e2));
      }
      const double overlap = convexOverlapArea(poly1, poly2);
      const double minArea = std::min(faceAreaCentroid(s1, f1).area, faceAreaCentroid(s2, f2).area);
      if (overlap > tolerance * minArea && overlap > best.overlap) best = {f1, f2, overlap};
    }
  }

  if (best.f1 < 0) {
    std::ostringstream msg;
    msg << "bondSharedFaces: bodies " << body1 << " and " << body2 << " share no face: ";
    if (bestParallel > tolerance)
      msg << "no face pair is parallel and opposite (smallest |n1.n2 + 1| = " << bestParallel << ", tolerance "
          << tolerance << ")";
    else if (!anyGapOk)
      msg << "no parallel opposite face pair is r1 + r2 = " << reach << " m apart (nearest misses by " << bestGap
          << " m, tolerance " << tolerance * size << " m)";
    else
      msg << "the parallel faces r1 + r2 apart do not overlap";
    throw std::invalid_argument(msg.str());
  }

  const FaceArea fa1 = faceAreaCentroid(s1, best.f1), fa2 = faceAreaCentroid(s2, best.f2);
  const Vec3 n1 = b1.orientation * s1.faces[best.f1].normal;
  const Vec3 n2 = b2.orientation * s2.faces[best.f2].normal;
  const Vec3 c1 = b1.position + b1.orientation * fa1.centroid;
  const Vec3 c2 = b2.position + b2.orientation * fa2.centroid;
  const double L0 = n1.dot(c2 - c1);
  if (!(L0 > 0))
    throw std::invalid_argument(
        "bondSharedFaces: the bond length L0 = n1.(c2 - c1) must be > 0; "
        "bonded bodies need a sweep radius > 0");
  const Vec3 n = (n1 - n2).normalized();
  const Vec3 V = 0.5 * (c1 + c2);
  Bond bond;
  bond.body1 = body1;
  bond.body2 = body2;
  bond.face1 = best.f1;
  bond.face2 = best.f2;
  bond.anchor1 = b1.orientation.conjugate() * (V - 0.5 * L0 * n - b1.position);
  bond.anchor2 = b2.orientation.conjugate() * (V + 0.5 * L0 * n - b2.position);
  bond.normal1 = s1.faces[best.f1].normal;
  bond.normal2 = s2.faces[best.f2].normal;
  bond.area = 0.5 * (fa1.area + fa2.area);
  bond.length = L0;
  scene.bonds.bonds.push_back(bond);
  // A new bond stiffens two bodies: the time step and the engines' buffers are
  // settled again at the next step, as after addBody.
  scene.invalidate();
  return static_cast<int>(scene.bonds.bonds.size()) - 1;
}

}  // namespace dsem
