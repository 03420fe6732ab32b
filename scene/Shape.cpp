#include "scene/Shape.hpp"

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>
#include <stdexcept>
#include <string>

namespace dsem {
namespace {

constexpr double kPi = std::numbers::pi;

// Accumulates zeroth, first and second moments of volume about the frame origin.
struct Moments {
  double m0 = 0;
  Vec3 m1 = Vec3::Zero();
  Mat3 m2 = Mat3::Zero();

  // Signed tetrahedron; the second moment uses the exact formula
  // int x x^T dV = V/20 (sum_i v_i v_i^T + s s^T), s = sum_i v_i.
  void addTetrahedron(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d) {
    const double v = (b - a).dot((c - a).cross(d - a)) / 6.0;
    const Vec3 s = a + b + c + d;
    m0 += v;
    m1 += v * s / 4.0;
    m2 +=
        v / 20.0 * (a * a.transpose() + b * b.transpose() + c * c.transpose() + d * d.transpose() + s * s.transpose());
  }
  // Triangular prism with bottom (a,b,c) and top (a,b,c) + h, as three tetrahedra.
  void addPrism(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& h) {
    const Vec3 a2 = a + h, b2 = b + h, c2 = c + h;
    addTetrahedron(a, b, c, a2);
    addTetrahedron(b, c, a2, b2);
    addTetrahedron(c, a2, b2, c2);
  }
};

UnitMassProperties fromMoments(const Moments& mo) {
  UnitMassProperties p;
  p.volume = mo.m0;
  p.centroid = mo.m1 / mo.m0;
  p.secondMoment = mo.m2 - mo.m0 * p.centroid * p.centroid.transpose();
  return p;
}

Vec3 newellNormal(const std::vector<Vec3>& v, const std::vector<int>& idx) {
  Vec3 n = Vec3::Zero();
  for (std::size_t k = 0; k < idx.size(); ++k) {
    const Vec3& p = v[idx[k]];
    const Vec3& q = v[idx[(k + 1) % idx.size()]];
    n += p.cross(q);
  }
  return n;  // length = 2 * area
}

// Solid angle of the spherical triangle (a,b,c), unit vectors (Van Oosterom & Strackee 1983).
double sphericalTriangleArea(const Vec3& a, const Vec3& b, const Vec3& c) {
  const double num = std::abs(a.dot(b.cross(c)));
  const double den = 1.0 + a.dot(b) + b.dot(c) + c.dot(a);
  return 2.0 * std::atan2(num, den);
}

// Integrals of u and u u^T over a spherical triangle, by radial projection of a
// flat triangle (dOmega = h / |p|^3 dA) and a degree-4 Dunavant rule on 4^4
// sub-triangles. The solid angle itself is taken from the exact formula.
void sphericalTriangleMoments(const Vec3& a, const Vec3& b, const Vec3& c, Vec3& first, Mat3& second) {
  static constexpr double wA = 0.223381589678011, pA = 0.445948490915965;
  static constexpr double wB = 0.109951743655322, pB = 0.091576213509771;
  const Vec3 nPlane = (b - a).cross(c - a);
  const double twiceArea = nPlane.norm();
  if (twiceArea <= 0) return;
  const double h = std::abs(a.dot(nPlane)) / twiceArea;  // distance of the flat plane from 0
  constexpr int levels = 16;                             // sub-divisions per side
  const Vec3 da = (b - a) / levels, db = (c - a) / levels;
  const double subArea = 0.5 * twiceArea / (levels * levels);
  auto integrate = [&](const Vec3& p0, const Vec3& p1, const Vec3& p2) {
    auto at = [&](double l0, double l1, double l2, double w) {
      const Vec3 p = l0 * p0 + l1 * p1 + l2 * p2;
      const double r = p.norm();
      const Vec3 u = p / r;
      const double jw = w * subArea * h / (r * r * r);
      first += jw * u;
      second += jw * u * u.transpose();
    };
    at(1 - 2 * pA, pA, pA, wA);
    at(pA, 1 - 2 * pA, pA, wA);
    at(pA, pA, 1 - 2 * pA, wA);
    at(1 - 2 * pB, pB, pB, wB);
    at(pB, 1 - 2 * pB, pB, wB);
    at(pB, pB, 1 - 2 * pB, wB);
  };
  for (int i = 0; i < levels; ++i)
    for (int j = 0; i + j < levels; ++j) {
      const Vec3 p = a + i * da + j * db;
      integrate(p, p + da, p + db);
      if (i + j + 1 < levels) integrate(p + da, p + da + db, p + db);
    }
}

}  // namespace

Mat3 UnitMassProperties::inertiaTensor() const { return secondMoment.trace() * Mat3::Identity() - secondMoment; }

void Shape::rebuildTopology() {
  if (vertices.size() < 4 || faces.size() < 4)
    throw std::invalid_argument("a sphero-polyhedron core needs at least 4 vertices and 4 faces");
  std::map<std::pair<int, int>, int> directed;
  edges.clear();
  for (auto& f : faces) {
    if (f.vertices.size() < 3) throw std::invalid_argument("a face needs at least 3 vertices");
    const Vec3 n = newellNormal(vertices, f.vertices);
    if (n.norm() <= 0) throw std::invalid_argument("degenerate face with zero area");
    f.normal = n.normalized();
    for (std::size_t k = 0; k < f.vertices.size(); ++k) {
      const int a = f.vertices[k], b = f.vertices[(k + 1) % f.vertices.size()];
      if (++directed[{a, b}] != 1) throw std::invalid_argument("faces are not consistently oriented");
      if (directed.count({b, a}) == 0) edges.push_back({std::min(a, b), std::max(a, b)});
    }
  }
  for (const auto& [e, count] : directed)
    if (directed.count({e.second, e.first}) == 0)
      throw std::invalid_argument("the core polyhedron is not closed (edge with a single face)");
}

CoreMeasures coreMeasures(const Shape& s) {
  CoreMeasures m;
  m.volume = polyhedronMassProperties(s.vertices, s.faces).volume;
  std::map<std::pair<int, int>, std::vector<int>> edgeFaces;
  for (std::size_t fi = 0; fi < s.faces.size(); ++fi) {
    const auto& f = s.faces[fi];
    m.area += 0.5 * newellNormal(s.vertices, f.vertices).norm();
    for (std::size_t k = 0; k < f.vertices.size(); ++k) {
      const int a = f.vertices[k], b = f.vertices[(k + 1) % f.vertices.size()];
      edgeFaces[{std::min(a, b), std::max(a, b)}].push_back(static_cast<int>(fi));
    }
  }
  for (const auto& [e, fs] : edgeFaces) {
    const double len = (s.vertices[e.first] - s.vertices[e.second]).norm();
    const double dot = std::clamp(s.faces[fs[0]].normal.dot(s.faces[fs[1]].normal), -1.0, 1.0);
    m.meanCurvatureIntegral += 0.5 * len * std::acos(dot);
  }
  return m;
}

double steinerVolume(const Shape& s) {
  const CoreMeasures m = coreMeasures(s);
  const double r = s.sweepRadius;
  return m.volume + m.area * r + m.meanCurvatureIntegral * r * r + 4.0 / 3.0 * kPi * r * r * r;
}

UnitMassProperties polyhedronMassProperties(const std::vector<Vec3>& vertices, const std::vector<Face>& faces) {
  Moments mo;
  const Vec3 origin = vertices.front();
  for (const auto& f : faces)
    for (std::size_t k = 1; k + 1 < f.vertices.size(); ++k)
      mo.addTetrahedron(origin, vertices[f.vertices[0]], vertices[f.vertices[k]], vertices[f.vertices[k + 1]]);
  if (!(mo.m0 > 0)) throw std::invalid_argument("polyhedron has no positive volume (inverted or flat)");
  return fromMoments(mo);
}

UnitMassProperties spheroMassProperties(const Shape& s) {
  Moments mo;
  const auto& V = s.vertices;
  const Vec3 origin = V.front();
  const double r = s.sweepRadius;
  // Core and face slabs (the face polygon swept by r along its normal).
  for (const auto& f : s.faces)
    for (std::size_t k = 1; k + 1 < f.vertices.size(); ++k) {
      const Vec3 &a = V[f.vertices[0]], &b = V[f.vertices[k]], &c = V[f.vertices[k + 1]];
      mo.addTetrahedron(origin, a, b, c);
      if (r > 0) mo.addPrism(a, b, c, r * f.normal);
    }
  if (r <= 0) return fromMoments(mo);

  // Edge wedges: cylinder sectors of radius r over the exterior dihedral angle.
  std::map<std::pair<int, int>, std::vector<int>> edgeFaces;
  std::vector<std::vector<int>> vertexFaces(V.size());
  for (std::size_t fi = 0; fi < s.faces.size(); ++fi) {
    const auto& f = s.faces[fi];
    for (std::size_t k = 0; k < f.vertices.size(); ++k) {
      const int a = f.vertices[k], b = f.vertices[(k + 1) % f.vertices.size()];
      edgeFaces[{std::min(a, b), std::max(a, b)}].push_back(static_cast<int>(fi));
      vertexFaces[a].push_back(static_cast<int>(fi));
    }
  }
  for (const auto& [e, fs] : edgeFaces) {
    const Vec3& a = V[e.first];
    const Vec3 d = V[e.second] - a;
    const double len = d.norm();
    const Vec3 t = d / len;
    const Vec3 u = s.faces[fs[0]].normal;
    const Vec3 n2 = s.faces[fs[1]].normal;
    const double alpha = std::acos(std::clamp(u.dot(n2), -1.0, 1.0));
    if (alpha <= 0) continue;
    const Vec3 w = (n2 - n2.dot(u) * u).normalized();
    (void)t;
    const Vec3 g1 = std::sin(alpha) * u + (1 - std::cos(alpha)) * w;
    const double ccc = alpha / 2 + std::sin(2 * alpha) / 4, sss = alpha / 2 - std::sin(2 * alpha) / 4;
    const double csc = std::sin(alpha) * std::sin(alpha) / 2;
    const Mat3 g2 = ccc * u * u.transpose() + sss * w * w.transpose() + csc * (u * w.transpose() + w * u.transpose());
    const Vec3 mbar = a + d / 2;
    const Mat3 mm = a * a.transpose() + 0.5 * (a * d.transpose() + d * a.transpose()) + d * d.transpose() / 3.0;
    const double area = alpha * r * r / 2;
    mo.m0 += len * area;
    mo.m1 += len * (area * mbar + r * r * r / 3 * g1);
    mo.m2 +=
        len * (area * mm + r * r * r / 3 * (mbar * g1.transpose() + g1 * mbar.transpose()) + r * r * r * r / 4 * g2);
  }
  // Vertex sectors: the ball of radius r restricted to the vertex's normal cone.
  for (std::size_t vi = 0; vi < V.size(); ++vi) {
    std::vector<Vec3> normals;
    for (int fi : vertexFaces[vi]) normals.push_back(s.faces[fi].normal);
    if (normals.size() < 3) continue;
    Vec3 mean = Vec3::Zero();
    for (const auto& n : normals) mean += n;
    mean.normalize();
    const Vec3 ex = (std::abs(mean.x()) < 0.9 ? Vec3::UnitX() : Vec3::UnitY()).cross(mean).normalized();
    const Vec3 ey = mean.cross(ex);
    std::sort(normals.begin(), normals.end(), [&](const Vec3& p, const Vec3& q) {
      return std::atan2(p.dot(ey), p.dot(ex)) < std::atan2(q.dot(ey), q.dot(ex));
    });
    double omega = 0;
    Vec3 first = Vec3::Zero();
    Mat3 second = Mat3::Zero();
    for (std::size_t k = 1; k + 1 < normals.size(); ++k) {
      omega += sphericalTriangleArea(normals[0], normals[k], normals[k + 1]);
      sphericalTriangleMoments(normals[0], normals[k], normals[k + 1], first, second);
    }
    const Vec3& v = V[vi];
    const double r3 = r * r * r, r4 = r3 * r, r5 = r4 * r;
    const double m0 = omega * r3 / 3;
    mo.m0 += m0;
    mo.m1 += m0 * v + r4 / 4 * first;
    mo.m2 += m0 * v * v.transpose() + r4 / 4 * (v * first.transpose() + first * v.transpose()) + r5 / 5 * second;
  }
  return fromMoments(mo);
}

PrincipalFrame finalizeShape(Shape& s) {
  if (!(s.sweepRadius >= 0)) throw std::invalid_argument("sweep radius must be >= 0");
  s.rebuildTopology();
  const UnitMassProperties p = spheroMassProperties(s);
  const Mat3 J = p.inertiaTensor();
  Eigen::SelfAdjointEigenSolver<Mat3> eig(J);
  Mat3 R = eig.eigenvectors();
  Vec3 principal = eig.eigenvalues();
  // Keep the input axes when they already are principal (a cube, an aligned box):
  // eigenvectors of repeated eigenvalues are otherwise an arbitrary rotation.
  const double offDiagonal = std::abs(J(0, 1)) + std::abs(J(0, 2)) + std::abs(J(1, 2));
  if (offDiagonal <= 1e-12 * J.trace()) {
    R.setIdentity();
    principal = J.diagonal();
  }
  if (R.determinant() < 0) R.col(2) = -R.col(2);
  for (auto& v : s.vertices) v = R.transpose() * (v - p.centroid);
  for (auto& f : s.faces) f.normal = R.transpose() * f.normal;
  s.volume = p.volume;
  s.unitInertia = principal;
  s.coreRadius = 0;
  for (const auto& v : s.vertices) s.coreRadius = std::max(s.coreRadius, v.norm());
  return {p.centroid, R};
}

Vec3 coreAxisRadii(const Shape& s) {
  Vec3 r = Vec3::Zero();
  for (const Vec3& v : s.vertices) {
    r.x() = std::max(r.x(), std::hypot(v.y(), v.z()));
    r.y() = std::max(r.y(), std::hypot(v.x(), v.z()));
    r.z() = std::max(r.z(), std::hypot(v.x(), v.y()));
  }
  return r;
}

std::vector<TurnRadii> turnRadii(const std::vector<Shape>& shapes) {
  std::vector<TurnRadii> radii;
  radii.reserve(shapes.size());
  for (const Shape& s : shapes) radii.push_back({coreAxisRadii(s), s.coreRadius});
  return radii;
}

}  // namespace dsem
