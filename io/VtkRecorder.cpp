#include "io/VtkRecorder.hpp"

#include "io/ParaviewState.hpp"

#include "io/RunOutput.hpp"
#include "scene/ParameterRules.hpp"
#include "scene/Scene.hpp"

#include <vtkCellData.h>
#include <vtkCellType.h>
#include <vtkDoubleArray.h>
#include <vtkErrorCode.h>
#include <vtkLogger.h>
#include <vtkObjectFactory.h>
#include <vtkOutputWindow.h>
#include <vtkIntArray.h>
#include <vtkLongLongArray.h>
#include <vtkPoints.h>
#include <vtkSmartPointer.h>
#include <vtkUnstructuredGrid.h>
#include <vtkXMLUnstructuredGridWriter.h>
#include <Eigen/Dense>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <system_error>

namespace dsem {
namespace {

namespace fs = std::filesystem;

constexpr int kParts = static_cast<int>(VtkRecorder::kPartNames.size());
constexpr const auto& kPartNames = VtkRecorder::kPartNames;

// ------------------------------------------------------------------ geometry

// Core vertices moved so that every face plane moves out by r: the sharp-edged
// envelope of the sphero-polyhedron. Where exactly three faces meet the offset
// d solves n_i . d = r exactly; where more meet the moved planes need not share
// a point, and the least-squares d is the closest compromise.
std::vector<Vec3> sharpDilatedVertices(const Shape& shape) {
  const double r = shape.sweepRadius;
  std::vector<Vec3> out = shape.vertices;
  if (r == 0) return out;
  std::vector<std::vector<int>> facesAt(shape.vertices.size());
  for (std::size_t f = 0; f < shape.faces.size(); ++f)
    for (int v : shape.faces[f].vertices) facesAt[v].push_back(static_cast<int>(f));
  for (std::size_t v = 0; v < out.size(); ++v) {
    const auto& incident = facesAt[v];
    if (incident.empty()) continue;
    Eigen::MatrixXd normals(incident.size(), 3);
    Vec3 normalSum = Vec3::Zero();
    for (std::size_t i = 0; i < incident.size(); ++i) {
      normals.row(i) = shape.faces[incident[i]].normal.transpose();
      normalSum += shape.faces[incident[i]].normal;
    }
    const auto qr = normals.colPivHouseholderQr();
    if (incident.size() >= 3 && qr.rank() == 3) {
      out[v] += qr.solve(Eigen::VectorXd::Constant(incident.size(), r));
    } else if (normalSum.norm() > 0) {
      // A vertex whose faces do not span space (a degenerate core) has no
      // corner to sharpen; moving it along the mean normal still shows it.
      out[v] += r * normalSum.normalized();
    }
  }
  return out;
}

// How one shape becomes one VTK cell: which shape vertex each cell point is.
struct CellLayout {
  int type = VTK_POLYHEDRON;
  std::vector<int> pointVertex;  // cell point i is shape vertex pointVertex[i]
  std::vector<Vec3> dilated;     // sharp-dilated shape vertices, body frame
};

std::vector<std::vector<int>> vertexNeighbours(const Shape& shape) {
  std::vector<std::vector<int>> nb(shape.vertices.size());
  auto link = [&](int a, int b) {
    if (std::find(nb[a].begin(), nb[a].end(), b) == nb[a].end()) nb[a].push_back(b);
  };
  for (const Face& f : shape.faces) {
    const std::size_t n = f.vertices.size();
    for (std::size_t k = 0; k < n; ++k) {
      link(f.vertices[k], f.vertices[(k + 1) % n]);
      link(f.vertices[(k + 1) % n], f.vertices[k]);
    }
  }
  return nb;
}

// The one neighbour of v outside `face`, or -1 when there is not exactly one.
int partnerOutside(const std::vector<std::vector<int>>& nb, int v, const std::vector<int>& face) {
  int partner = -1;
  for (int w : nb[v]) {
    if (std::find(face.begin(), face.end(), w) != face.end()) continue;
    if (partner >= 0) return -1;
    partner = w;
  }
  return partner;
}

bool adjacent(const std::vector<std::vector<int>>& nb, int a, int b) {
  return std::find(nb[a].begin(), nb[a].end(), b) != nb[a].end();
}

// Extrudes `base` (a face) across the cell: point i + n is the partner of base
// point i. Fails unless the partners are distinct and form a face of the same
// cycle, i.e. the shape really is a prism (wedge or hexahedron) on that base.
bool extrude(const std::vector<std::vector<int>>& nb, const std::vector<int>& base, std::vector<int>& points) {
  const std::size_t n = base.size();
  points = base;
  for (std::size_t i = 0; i < n; ++i) {
    const int p = partnerOutside(nb, base[i], base);
    if (p < 0 || std::find(points.begin(), points.end(), p) != points.end()) return false;
    points.push_back(p);
  }
  for (std::size_t i = 0; i < n; ++i)
    if (!adjacent(nb, points[n + i], points[n + (i + 1) % n])) return false;
  return true;
}

CellLayout layoutOf(const Shape& shape) {
  CellLayout layout;
  layout.dilated = sharpDilatedVertices(shape);
  const auto nb = vertexNeighbours(shape);
  auto countFaces = [&](std::size_t corners) {
    return std::count_if(shape.faces.begin(), shape.faces.end(),
                         [&](const Face& f) { return f.vertices.size() == corners; });
  };
  if (shape.vertices.size() == 6 && shape.faces.size() == 5 && countFaces(3) == 2 && countFaces(4) == 3) {
    // vtkWedge: the right-hand normal of triangle (0, 1, 2) points away from
    // (3, 4, 5) (its documented convention; its face list is then outward and
    // the cell's volume, by its own tetrahedra, positive). A face listed
    // counter-clockwise from outside is exactly that.
    const auto tri =
        std::find_if(shape.faces.begin(), shape.faces.end(), [](const Face& f) { return f.vertices.size() == 3; });
    if (extrude(nb, tri->vertices, layout.pointVertex)) {
      layout.type = VTK_WEDGE;
      return layout;
    }
  }
  if (shape.vertices.size() == 8 && shape.faces.size() == 6 && countFaces(4) == 6) {
    // vtkHexahedron: quad (0, 1, 2, 3)'s right-hand normal points into the
    // cell, towards (4, 5, 6, 7); an outward counter-clockwise face reversed.
    const std::vector<int>& f = shape.faces[0].vertices;
    if (extrude(nb, {f[0], f[3], f[2], f[1]}, layout.pointVertex)) {
      layout.type = VTK_HEXAHEDRON;
      return layout;
    }
  }
  layout.type = VTK_POLYHEDRON;
  layout.pointVertex.resize(shape.vertices.size());
  for (std::size_t i = 0; i < shape.vertices.size(); ++i) layout.pointVertex[i] = static_cast<int>(i);
  return layout;
}

// Layouts are made once per shape per frame, only for the shapes drawn.
class CellLayouts {
 public:
  explicit CellLayouts(const Scene& scene) : scene_(scene), layouts_(scene.shapes.size()), made_(scene.shapes.size()) {}
  const CellLayout& of(int shape) {
    if (!made_[shape]) {
      layouts_[shape] = layoutOf(scene_.shapes[shape]);
      made_[shape] = true;
    }
    return layouts_[shape];
  }

 private:
  const Scene& scene_;
  std::vector<CellLayout> layouts_;
  std::vector<bool> made_;
};

void addBodyCell(vtkUnstructuredGrid& grid, vtkPoints& points, const Body& body, const Shape& shape,
                 const CellLayout& layout, std::vector<vtkIdType>& ids, std::vector<vtkIdType>& faceStream) {
  const vtkIdType first = points.GetNumberOfPoints();
  ids.clear();
  for (int v : layout.pointVertex) {
    const Vec3 world = body.position + body.orientation * layout.dilated[v];
    ids.push_back(points.InsertNextPoint(world.data()));
  }
  if (layout.type != VTK_POLYHEDRON) {
    grid.InsertNextCell(layout.type, static_cast<vtkIdType>(ids.size()), ids.data());
    return;
  }
  // Polyhedron points are the shape's vertices in order; its faces, listed
  // counter-clockwise from outside, are the outward faces VTK expects.
  faceStream.clear();
  for (const Face& f : shape.faces) {
    faceStream.push_back(static_cast<vtkIdType>(f.vertices.size()));
    for (int v : f.vertices) faceStream.push_back(first + v);
  }
  grid.InsertNextCell(VTK_POLYHEDRON, static_cast<vtkIdType>(ids.size()), ids.data(),
                      static_cast<vtkIdType>(shape.faces.size()), faceStream.data());
}

// --------------------------------------------------------------------- arrays

template <class Array>
vtkSmartPointer<Array> addCellArray(vtkUnstructuredGrid& grid, const char* name, int components, vtkIdType cells) {
  auto a = vtkSmartPointer<Array>::New();
  a->SetName(name);
  a->SetNumberOfComponents(components);
  a->SetNumberOfTuples(cells);
  grid.GetCellData()->AddArray(a);
  return a;
}

vtkSmartPointer<vtkUnstructuredGrid> emptyGrid(vtkIdType cells, vtkIdType pointsPerCell) {
  auto grid = vtkSmartPointer<vtkUnstructuredGrid>::New();
  auto points = vtkSmartPointer<vtkPoints>::New();
  points->SetDataTypeToDouble();  // um-scale displacements on a cm-scale disc need double
  points->Allocate(cells * pointsPerCell);
  grid->SetPoints(points);
  grid->AllocateEstimate(cells, pointsPerCell);
  return grid;
}

// ---------------------------------------------------------------------- files

void renameInto(const fs::path& tmp, const fs::path& path) {
  std::error_code ec;
  fs::rename(tmp, path, ec);  // atomic on POSIX: readers see the old file or the new one
  if (ec) {
    fs::remove(tmp, ec);
    throw std::runtime_error("VtkRecorder: cannot rename '" + tmp.string() + "' to '" + path.string() +
                             "': " + ec.message());
  }
}

fs::path tmpPathOf(const fs::path& path) { return path.string() + ".tmp"; }

// VTK's own messages (a writer's error trace, warnings) go to a log beside the
// frames, vtk.log in the frames' folder, not to the terminal: the run's
// own error names the file and the reason in one line.
constexpr const char* kVtkLogName = "vtk.log";

class VtkLogWindow : public vtkOutputWindow {
 public:
  static VtkLogWindow* New();
  vtkTypeMacro(VtkLogWindow, vtkOutputWindow)
  void DisplayText(const char* text) override {
    if (log.empty() || !text) return;
    if (std::FILE* f = std::fopen(log.c_str(), "a")) {
      std::fputs(text, f);
      std::fputc('\n', f);
      std::fclose(f);
    }
  }
  std::string log;  // "" until a recorder names its folder
};
vtkStandardNewMacro(VtkLogWindow);

// Installed once, the first time a frame is written; its log follows the folder.
void routeVtkMessagesTo(const fs::path& dir) {
  static vtkSmartPointer<VtkLogWindow> window = [] {
    auto w = vtkSmartPointer<VtkLogWindow>::New();
    vtkOutputWindow::SetInstance(w);
    // VTK 9 also logs errors to stderr itself (vtkLogger); the window has them.
    vtkLogger::SetStderrVerbosity(vtkLogger::VERBOSITY_OFF);
    return w;
  }();
  window->log = (dir / kVtkLogName).string();
}

// A writer's error code in words: below VTK's own range it is the system's errno.
std::string vtkErrorText(unsigned long code) {
  if (code == 0) return "the writer failed without an error code";
  if (code > 0 && code < vtkErrorCode::FirstVTKErrorCode) return systemErrorText(static_cast<int>(code));
  const char* text = vtkErrorCode::GetStringFromErrorCode(code);
  return std::string(text ? text : "unknown error") + " (VTK error code " + std::to_string(code) + ")";
}

void writeGrid(vtkUnstructuredGrid& grid, const fs::path& path) {
  routeVtkMessagesTo(path.parent_path());
  const fs::path tmp = tmpPathOf(path);
  auto writer = vtkSmartPointer<vtkXMLUnstructuredGridWriter>::New();
  writer->SetInputData(&grid);
  writer->SetFileName(tmp.c_str());
  writer->SetDataModeToAppended();
  writer->EncodeAppendedDataOff();  // raw bytes: base64 would add a third to every file
  writer->SetCompressorTypeToZLib();
  writer->SetHeaderTypeToUInt64();  // block sizes past 4 GiB stay representable
  const int ok = writer->Write();
  if (ok != 1 || writer->GetErrorCode() != 0) {
    std::error_code ec;
    fs::remove(tmp, ec);
    throw std::runtime_error("VtkRecorder: cannot write '" + tmp.string() + "': " +
                             vtkErrorText(writer->GetErrorCode()) + " (VTK's own report: " +
                             (path.parent_path() / kVtkLogName).string() + ")");
  }
  renameInto(tmp, path);
}

void writeText(const std::string& text, const fs::path& path) {
  const fs::path tmp = tmpPathOf(path);
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw std::runtime_error("VtkRecorder: cannot open '" + tmp.string() + "' for writing");
    out << text;
    out.close();
    if (!out) {
      std::error_code ec;
      fs::remove(tmp, ec);
      throw std::runtime_error("VtkRecorder: cannot write '" + tmp.string() + "'");
    }
  }
  renameInto(tmp, path);
}

// The times read back bit-identical.
std::string exact(double v) { return roundTripText(v); }

}  // namespace

std::string VtkRecorder::partFileName(int part, long step) {
  if (part < 0 || part >= kParts) throw std::out_of_range("VtkRecorder: part must be 0-3");
  char buf[64];
  std::snprintf(buf, sizeof buf, "%s_%09ld.vtu", kPartNames[part], step);
  return buf;
}

void VtkRecorder::checkOwnParameters(const Scene* scene) const {
  const ParameterRules rules(*this);
  if (directory.empty()) rules.fail("directory", "directory (the output directory) must not be empty");
  if (baseName.empty()) rules.fail("base_name", "base_name (baseName in C++) must not be empty");
  if (!scene || !restored) return;
  long previous = -1;
  for (const auto& f : frames_) {
    if (f.step <= previous) rules.fail("frames", "its frames are not in increasing step order");
    previous = f.step;
    rules.finite("frames", f.time, "a frame time");
  }
  rules.perBody("reference_positions", referencePositions_.size(), *scene, "reference positions");
  for (const Vec3& p : referencePositions_) rules.finite("reference_positions", p, "a reference position");
}

void VtkRecorder::prepare(Scene& scene) { checkParameters(&scene); }

namespace {

fs::path createOutputDirectory(const std::string& directory) {
  const fs::path dir(directory);
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec || !fs::is_directory(dir))
    throw std::runtime_error("VtkRecorder: cannot create the output directory '" + directory +
                             "': " + (ec ? ec.message() : std::string("not a directory")));
  return dir;
}

// The number of frames at steps before `step`: those at this step or later
// belong to a timeline this one replaces (a restart from a checkpoint taken
// before them).
template <class Frame>
std::size_t framesBefore(const std::vector<Frame>& frames, long step) {
  return static_cast<std::size_t>(
      std::lower_bound(frames.begin(), frames.end(), step, [](const Frame& f, long s) { return f.step < s; }) -
      frames.begin());
}

// The broken bonds, per body and in all, and the first record of each bond
// (the break that broke it; -1: none).
struct BreakTally {
  std::vector<int> brokenAt;
  long brokenCount = 0;
  std::vector<int> breakOf;
};

BreakTally tallyBreaks(const Scene& scene) {
  const std::vector<Body>& bodies = scene.bodies;
  const std::vector<Bond>& bonds = scene.bonds.bonds;
  BreakTally t{std::vector<int>(bodies.size(), 0), 0, std::vector<int>(bonds.size(), -1)};
  for (const Bond& b : bonds)
    if (b.broken) {
      ++t.brokenCount;
      if (b.body1 >= 0 && b.body1 < static_cast<int>(bodies.size())) ++t.brokenAt[b.body1];
      if (b.body2 >= 0 && b.body2 < static_cast<int>(bodies.size())) ++t.brokenAt[b.body2];
    }
  const std::vector<BondBreak>& breaks = scene.bonds.breaks;
  for (std::size_t k = 0; k < breaks.size(); ++k) {
    const int b = breaks[k].bond;
    if (b >= 0 && b < static_cast<int>(bonds.size()) && t.breakOf[b] < 0) t.breakOf[b] = static_cast<int>(k);
  }
  return t;
}

// Particles (the free bodies) or walls (the fixed ones): the same cells, walls
// with fewer fields. Displacements count from `reference`.
void writeBodies(const Scene& scene, bool walls, const std::vector<Vec3>& reference, const BreakTally& tally,
                 CellLayouts& layouts, const fs::path& file) {
  const std::vector<Body>& bodies = scene.bodies;
  std::vector<vtkIdType> ids, faceStream;
  std::vector<int> drawn;
  for (std::size_t i = 0; i < bodies.size(); ++i)
    if (bodies[i].isFixed(kDofAll) == walls) drawn.push_back(static_cast<int>(i));
  const auto n = static_cast<vtkIdType>(drawn.size());
  auto grid = emptyGrid(n, 8);
  auto id = addCellArray<vtkIntArray>(*grid, "id", 1, n);
  auto velocity = addCellArray<vtkDoubleArray>(*grid, "velocity", 3, n);
  vtkSmartPointer<vtkDoubleArray> displacement, angularVelocity;
  vtkSmartPointer<vtkIntArray> broken;
  if (!walls) {
    displacement = addCellArray<vtkDoubleArray>(*grid, "displacement", 3, n);
    angularVelocity = addCellArray<vtkDoubleArray>(*grid, "angular_velocity", 3, n);
    broken = addCellArray<vtkIntArray>(*grid, "broken_bonds", 1, n);
  }
  for (vtkIdType c = 0; c < n; ++c) {
    const int i = drawn[c];
    const Body& b = bodies[i];
    addBodyCell(*grid, *grid->GetPoints(), b, scene.shapes[b.shape], layouts.of(b.shape), ids, faceStream);
    id->SetValue(c, i);
    velocity->SetTypedTuple(c, b.velocity.data());
    if (walls) continue;
    const Vec3 u = b.position - reference[i];
    displacement->SetTypedTuple(c, u.data());
    angularVelocity->SetTypedTuple(c, b.angularVelocity.data());
    broken->SetValue(c, tally.brokenAt[i]);
  }
  writeGrid(*grid, file);
}

// A bond's state for the pictures: 0 intact, else how it broke, 1 in tension,
// 2 in shear, 3 both (the rock law's mechanism, or the paper's mode I or II).
int bondState(const Bond& b, const BondBreak* record) {
  if (!b.broken) return 0;
  if (!record) return 1;
  if (record->mechanism != BreakMechanism::None) return static_cast<int>(record->mechanism);
  return record->mode == BreakMode::ModeII ? 2 : 1;
}

// Bonds: a line between the two bodies' centres, two points per bond.
void writeBonds(const Scene& scene, const BreakTally& tally, const fs::path& file) {
  const std::vector<Body>& bodies = scene.bodies;
  const std::vector<Bond>& bonds = scene.bonds.bonds;
  const std::vector<BondBreak>& breaks = scene.bonds.breaks;
  const auto n = static_cast<vtkIdType>(bonds.size());
  auto grid = emptyGrid(n, 2);
  auto bondId = addCellArray<vtkIntArray>(*grid, "bond", 1, n);
  auto epsN = addCellArray<vtkDoubleArray>(*grid, "eps_n", 1, n);
  auto epsT = addCellArray<vtkDoubleArray>(*grid, "eps_t", 1, n);
  auto intact = addCellArray<vtkIntArray>(*grid, "intact", 1, n);
  auto mode = addCellArray<vtkIntArray>(*grid, "mode", 1, n);
  auto mechanism = addCellArray<vtkIntArray>(*grid, "mechanism", 1, n);
  auto state = addCellArray<vtkIntArray>(*grid, "state", 1, n);
  vtkPoints& points = *grid->GetPoints();
  for (vtkIdType k = 0; k < n; ++k) {
    const Bond& b = bonds[k];
    const std::array<vtkIdType, 2> line = {points.InsertNextPoint(bodies[b.body1].position.data()),
                                           points.InsertNextPoint(bodies[b.body2].position.data())};
    grid->InsertNextCell(VTK_LINE, 2, line.data());
    bondId->SetValue(k, static_cast<int>(k));
    epsN->SetValue(k, b.strainNormal);
    epsT->SetValue(k, b.strainTangential);
    intact->SetValue(k, b.broken ? 0 : 1);
    // 0 also for a broken bond without a break record ("intact" tells them apart).
    const int record = tally.breakOf[k];
    const BondBreak* broke = b.broken && record >= 0 ? &breaks[record] : nullptr;
    mode->SetValue(k, broke ? static_cast<int>(broke->mode) : 0);
    mechanism->SetValue(k, broke ? static_cast<int>(broke->mechanism) : 0);
    state->SetValue(k, bondState(b, broke));
  }
  writeGrid(*grid, file);
}

// Cracks: face1 of body1 moved out by r, onto the mid-plane of the bond.
void writeCracks(const Scene& scene, const BreakTally& tally, const fs::path& file) {
  const std::vector<Body>& bodies = scene.bodies;
  const std::vector<Bond>& bonds = scene.bonds.bonds;
  const std::vector<BondBreak>& breaks = scene.bonds.breaks;
  const auto n = static_cast<vtkIdType>(tally.brokenCount);
  auto grid = emptyGrid(n, 4);
  auto bondId = addCellArray<vtkIntArray>(*grid, "bond", 1, n);
  auto breakTime = addCellArray<vtkDoubleArray>(*grid, "break_time", 1, n);
  auto breakStep = addCellArray<vtkLongLongArray>(*grid, "break_step", 1, n);
  auto mode = addCellArray<vtkIntArray>(*grid, "mode", 1, n);
  auto mechanism = addCellArray<vtkIntArray>(*grid, "mechanism", 1, n);
  auto state = addCellArray<vtkIntArray>(*grid, "state", 1, n);
  auto epsN = addCellArray<vtkDoubleArray>(*grid, "eps_n", 1, n);
  auto epsT = addCellArray<vtkDoubleArray>(*grid, "eps_t", 1, n);
  vtkPoints& points = *grid->GetPoints();
  constexpr double unknown = std::numeric_limits<double>::quiet_NaN();
  std::vector<vtkIdType> ids;
  vtkIdType c = 0;
  for (std::size_t k = 0; k < bonds.size(); ++k) {
    const Bond& b = bonds[k];
    if (!b.broken) continue;
    const Body& body = bodies[b.body1];
    const Shape& shape = scene.shapes[body.shape];
    const Face& face = shape.faces[b.face1];
    const Vec3 lift = shape.sweepRadius * (body.orientation * face.normal);
    ids.clear();
    for (int v : face.vertices) {
      const Vec3 p = body.position + body.orientation * shape.vertices[v] + lift;
      ids.push_back(points.InsertNextPoint(p.data()));
    }
    grid->InsertNextCell(VTK_POLYGON, static_cast<vtkIdType>(ids.size()), ids.data());
    bondId->SetValue(c, static_cast<int>(k));
    const BondBreak* record = tally.breakOf[k] >= 0 ? &breaks[tally.breakOf[k]] : nullptr;
    // A bond broken without a record (set by hand) shows as step -1, mode 0, NaN.
    breakTime->SetValue(c, record ? record->time : unknown);
    breakStep->SetValue(c, record ? record->step : -1);
    mode->SetValue(c, record ? static_cast<int>(record->mode) : 0);
    mechanism->SetValue(c, record ? static_cast<int>(record->mechanism) : 0);
    state->SetValue(c, bondState(b, record));
    epsN->SetValue(c, record ? record->strainNormal : unknown);
    epsT->SetValue(c, record ? record->strainTangential : unknown);
    ++c;
  }
  writeGrid(*grid, file);
}

// What the state file shows of this frame: every body in view, the
// displacement colours up to the largest displacement.
ParaviewView frameView(const Scene& scene, const std::vector<Vec3>& reference, double time) {
  ParaviewView v;
  v.time = time;
  Vec3 low = Vec3::Constant(INFINITY), high = Vec3::Constant(-INFINITY);
  for (std::size_t i = 0; i < scene.bodies.size(); ++i) {
    const Body& b = scene.bodies[i];
    low = low.cwiseMin(b.position);
    high = high.cwiseMax(b.position);
    if (!b.isFixed(kDofAll) && i < reference.size())
      v.largestDisplacement = std::max(v.largestDisplacement, (b.position - reference[i]).norm());
  }
  if (scene.bodies.empty()) return v;
  const Vec3 centre = 0.5 * (low + high);
  for (int k = 0; k < 3; ++k) v.centre[k] = centre[k];
  const double half = 0.5 * std::max(high.y() - low.y(), high.x() - low.x());
  v.halfHeight = half > 0 ? 1.15 * half : 1;
  return v;
}

}  // namespace

void VtkRecorder::writeFrame(const Scene& scene) {
  const long step = scene.clock.step;
  if (!frames_.empty() && frames_.back().step == step) return;
  const fs::path dir = createOutputDirectory(directory);
  const std::size_t kept = framesBefore(frames_, step);

  // State is committed only once the frame's files are written, so a failed
  // write leaves the recorder as it was.
  const std::vector<Body>& bodies = scene.bodies;
  const std::vector<Vec3>* reference = &referencePositions_;
  std::vector<Vec3> newReference;
  if (kept == 0 || referencePositions_.size() < bodies.size()) {
    // Bodies added after the first frame are measured from where they first appear.
    newReference = kept == 0 ? std::vector<Vec3>() : referencePositions_;
    for (std::size_t i = newReference.size(); i < bodies.size(); ++i) newReference.push_back(bodies[i].position);
    reference = &newReference;
  }

  const BreakTally tally = tallyBreaks(scene);
  CellLayouts layouts(scene);
  writeBodies(scene, false, *reference, tally, layouts, dir / partFileName(0, step));
  writeBodies(scene, true, *reference, tally, layouts, dir / partFileName(3, step));
  writeBonds(scene, tally, dir / partFileName(1, step));
  writeCracks(scene, tally, dir / partFileName(2, step));

  frames_.resize(kept);
  frames_.push_back({step, scene.clock.time});
  ParaviewView view = frameView(scene, *reference, scene.clock.time);
  if (reference == &newReference) referencePositions_ = std::move(newReference);
  writeCollections();
  writeParaviewState(view);
}

void VtkRecorder::writeParaviewState(ParaviewView view) const {
  const fs::path dir = collectionDirectory.empty() ? fs::path(directory) : fs::path(collectionDirectory);
  view.collectionFile = fs::absolute(dir / (baseName + ".pvd")).lexically_normal().string();
  writeText(paraviewStateText(view), dir / (baseName + ".pvsm"));
}

void VtkRecorder::writeCollections() const {
  // The collections may live above the frames (a run's DIR/scene.pvd over
  // DIR/vtk/): they name the frames relative to where they are.
  const fs::path dir = collectionDirectory.empty() ? fs::path(directory) : fs::path(collectionDirectory);
  if (!collectionDirectory.empty()) {
    std::error_code ec;
    fs::create_directories(dir, ec);
    if (ec) throw std::runtime_error("VtkRecorder: cannot create '" + collectionDirectory + "': " + ec.message());
  }
  const fs::path prefix = collectionDirectory.empty() ? fs::path() : fs::path(directory).lexically_relative(dir);
  auto fileOf = [&](int part, long step) { return (prefix / partFileName(part, step)).generic_string(); };
  std::ostringstream pvd;
  pvd << "<?xml version=\"1.0\"?>\n"
      << "<VTKFile type=\"Collection\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
      << "  <Collection>\n";
  for (const Frame& f : frames_)
    for (int part = 0; part < kParts; ++part)
      pvd << "    <DataSet timestep=\"" << exact(f.time) << "\" group=\"\" part=\"" << part << "\" name=\""
          << kPartNames[part] << "\" file=\"" << fileOf(part, f.step) << "\"/>\n";
  pvd << "  </Collection>\n"
      << "</VTKFile>\n";
  writeText(pvd.str(), dir / (baseName + ".pvd"));

  // VisIt's list of files: !NBLOCKS first, then per time step its !TIME and
  // its block files (VisIt user manual, "Creating .visit Files"). VisIt before
  // 3.1.2 took interleaved !TIME lines for file names (visit-dav/visit#4672).
  std::ostringstream visit;
  visit << "!NBLOCKS " << kParts << "\n";
  for (const Frame& f : frames_) {
    visit << "!TIME " << exact(f.time) << "\n";
    for (int part = 0; part < kParts; ++part) visit << fileOf(part, f.step) << "\n";
  }
  writeText(visit.str(), dir / (baseName + ".visit"));
}

std::string vtkWriterErrorText(unsigned long code) { return vtkErrorText(code); }

}  // namespace dsem
