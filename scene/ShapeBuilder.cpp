#include "scene/ShapeBuilder.hpp"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/convex_hull_3.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>

namespace dsem {
namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = Kernel::Point_3;
using Mesh = CGAL::Surface_mesh<Point>;

double extentOf(const std::vector<Vec3>& pts) {
  Vec3 lo = pts.front(), hi = pts.front();
  for (const auto& p : pts) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  return (hi - lo).norm();
}

// Convex hull as polygonal faces (outward, counter-clockwise) over the used points.
void hullPolyhedron(const std::vector<Vec3>& points, std::vector<Vec3>& outVertices, std::vector<Face>& outFaces) {
  if (points.size() < 4) throw std::invalid_argument("a convex hull needs at least 4 points");
  std::vector<Point> cp;
  cp.reserve(points.size());
  for (const auto& p : points) cp.emplace_back(p.x(), p.y(), p.z());
  Mesh mesh;
  CGAL::convex_hull_3(cp.begin(), cp.end(), mesh);
  if (mesh.number_of_faces() < 4) throw std::invalid_argument("points are coplanar: the hull has no volume");

  std::vector<Vec3> hv;
  std::map<Mesh::Vertex_index, int> vid;
  for (auto v : mesh.vertices()) {
    const Point& p = mesh.point(v);
    vid[v] = static_cast<int>(hv.size());
    hv.emplace_back(p.x(), p.y(), p.z());
  }
  const double tol = 1e-9 * extentOf(hv);
  // Group hull triangles by their plane: a convex polyhedron has one face per normal.
  struct Group {
    Vec3 normal;
    double offset;
    std::vector<int> verts;
  };
  std::vector<Group> groups;
  for (auto f : mesh.faces()) {
    std::vector<int> tri;
    for (auto v : CGAL::vertices_around_face(mesh.halfedge(f), mesh)) tri.push_back(vid[v]);
    const Vec3 n = (hv[tri[1]] - hv[tri[0]]).cross(hv[tri[2]] - hv[tri[0]]).normalized();
    const double d = n.dot(hv[tri[0]]);
    auto g = std::find_if(groups.begin(), groups.end(), [&](const Group& q) {
      return (q.normal - n).norm() < 1e-7 && std::abs(q.offset - d) < tol * 10;
    });
    if (g == groups.end())
      groups.push_back({n, d, tri});
    else
      g->verts.insert(g->verts.end(), tri.begin(), tri.end());
  }
  std::vector<int> remap(hv.size(), -1);
  outVertices.clear();
  outFaces.clear();
  for (auto& g : groups) {
    std::sort(g.verts.begin(), g.verts.end());
    g.verts.erase(std::unique(g.verts.begin(), g.verts.end()), g.verts.end());
    Vec3 c = Vec3::Zero();
    for (int v : g.verts) c += hv[v];
    c /= static_cast<double>(g.verts.size());
    const Vec3 ex = (hv[g.verts[0]] - c).normalized();
    const Vec3 ey = g.normal.cross(ex);
    std::sort(g.verts.begin(), g.verts.end(), [&](int a, int b) {
      return std::atan2((hv[a] - c).dot(ey), (hv[a] - c).dot(ex)) <
             std::atan2((hv[b] - c).dot(ey), (hv[b] - c).dot(ex));
    });
    // Drop vertices that lie on a straight edge of the merged polygon.
    std::vector<int> poly;
    const std::size_t n = g.verts.size();
    for (std::size_t k = 0; k < n; ++k) {
      const Vec3& p = hv[g.verts[(k + n - 1) % n]];
      const Vec3& q = hv[g.verts[k]];
      const Vec3& r = hv[g.verts[(k + 1) % n]];
      if ((q - p).cross(r - q).dot(g.normal) > tol * (r - p).norm()) poly.push_back(g.verts[k]);
    }
    Face face;
    for (int v : poly) {
      if (remap[v] < 0) {
        remap[v] = static_cast<int>(outVertices.size());
        outVertices.push_back(hv[v]);
      }
      face.vertices.push_back(remap[v]);
    }
    face.normal = g.normal;
    outFaces.push_back(face);
  }
}

Shape finalizeWithFrame(Shape s, PrincipalFrame* frame) {
  const PrincipalFrame pf = finalizeShape(s);
  if (frame) *frame = pf;
  return s;
}

}  // namespace

Shape convexHullShape(const std::vector<Vec3>& points, double sweepRadius, PrincipalFrame* frame) {
  Shape s;  // finalizeShape refuses a negative sweep radius
  s.sweepRadius = sweepRadius;
  hullPolyhedron(points, s.vertices, s.faces);
  return finalizeWithFrame(std::move(s), frame);
}

Shape erodedCellShape(const std::vector<Vec3>& cellVertices, double sweepRadius, PrincipalFrame* frame) {
  if (!(sweepRadius > 0)) throw std::invalid_argument("erosion needs a sweep radius > 0");
  std::vector<Vec3> hv;
  std::vector<Face> hf;
  hullPolyhedron(cellVertices, hv, hf);
  std::vector<Vec3> n;
  std::vector<double> d;
  for (const auto& f : hf) {
    n.push_back(f.normal);
    d.push_back(f.normal.dot(hv[f.vertices[0]]) - sweepRadius);
  }
  const double scale = extentOf(hv);
  const double tol = 1e-10 * scale;
  std::vector<Vec3> eroded;
  const std::size_t m = n.size();
  for (std::size_t i = 0; i < m; ++i)
    for (std::size_t j = i + 1; j < m; ++j)
      for (std::size_t k = j + 1; k < m; ++k) {
        Mat3 A;
        A.row(0) = n[i];
        A.row(1) = n[j];
        A.row(2) = n[k];
        if (std::abs(A.determinant()) < 1e-12) continue;
        const Vec3 x = A.partialPivLu().solve(Vec3(d[i], d[j], d[k]));
        bool inside = true;
        for (std::size_t q = 0; q < m && inside; ++q) inside = n[q].dot(x) <= d[q] + tol;
        if (!inside) continue;
        const bool dup =
            std::any_of(eroded.begin(), eroded.end(), [&](const Vec3& e) { return (e - x).norm() < 1e3 * tol; });
        if (!dup) eroded.push_back(x);
      }
  if (eroded.size() < 4)
    throw std::invalid_argument("sweep radius " + std::to_string(sweepRadius) + " m is too large to erode this cell");
  Shape s;
  s.sweepRadius = sweepRadius;
  try {
    hullPolyhedron(eroded, s.vertices, s.faces);
  } catch (const std::invalid_argument&) {
    throw std::invalid_argument("sweep radius " + std::to_string(sweepRadius) + " m erodes this cell to nothing");
  }
  return finalizeWithFrame(std::move(s), frame);
}

Shape boxShape(const Vec3& h, double sweepRadius) {
  if (!(h.minCoeff() > 0)) throw std::invalid_argument("box half extents must be > 0");
  Shape s;
  s.sweepRadius = sweepRadius;
  for (int i = 0; i < 8; ++i)
    s.vertices.emplace_back((i & 1 ? 1 : -1) * h.x(), (i & 2 ? 1 : -1) * h.y(), (i & 4 ? 1 : -1) * h.z());
  // Counter-clockwise seen from outside.
  const int quads[6][4] = {{0, 4, 6, 2}, {1, 3, 7, 5}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 2, 3, 1}, {4, 5, 7, 6}};
  for (const auto& q : quads) s.faces.push_back({{q[0], q[1], q[2], q[3]}, Vec3::Zero()});
  finalizeShape(s);
  return s;
}

Shape triangularPrismShape(const Vec3& a, const Vec3& b, const Vec3& c, double height, double sweepRadius,
                           PrincipalFrame* frame) {
  const Vec3 h(0, 0, height);
  return convexHullShape({a, b, c, a + h, b + h, c + h}, sweepRadius, frame);
}

}  // namespace dsem
