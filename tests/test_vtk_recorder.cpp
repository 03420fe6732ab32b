// VtkRecorder: a small CCNBD disc recorded every 5 steps and once at the end,
// read back with VTK's own XML readers and checked against the scene: which
// bodies and bonds become which cells, the fields, the sharp dilation (the
// wedges are the meshed prisms again), the crack polygons, the .pvd and .visit
// collections, the compressed appended encoding, the restart rule (a frame at
// an earlier step drops the later ones) and the errors.
#include "TestSupport.hpp"
#include "io/VtkRecorder.hpp"
#include "scene/Scene.hpp"
#include "scene/ShapeBuilder.hpp"
#include "specimens/CcnbdScene.hpp"

#include <gtest/gtest.h>

#include <vtkCell.h>
#include <vtkCellData.h>
#include <vtkCellType.h>
#include <vtkDataArray.h>
#include <vtkHexahedron.h>
#include <vtkIdList.h>
#include <vtkNew.h>
#include <vtkObject.h>
#include <vtkPoints.h>
#include <vtkSmartPointer.h>
#include <vtkTetra.h>
#include <vtkUnstructuredGrid.h>
#include <vtkWedge.h>
#include <vtkXMLDataElement.h>
#include <vtkXMLDataParser.h>
#include <vtkXMLUnstructuredGridReader.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

namespace {

using namespace dsem;
using dsem::testing::slurp;
using dsem::testing::TempDir;
namespace fs = std::filesystem;

constexpr long kPeriod = 5;

vtkSmartPointer<vtkUnstructuredGrid> readGrid(const std::string& path) {
  auto reader = vtkSmartPointer<vtkXMLUnstructuredGridReader>::New();
  reader->SetFileName(path.c_str());
  reader->Update();
  EXPECT_EQ(reader->GetErrorCode(), 0u) << path;
  vtkSmartPointer<vtkUnstructuredGrid> grid = reader->GetOutput();
  return grid;
}

vtkDataArray* cellArray(vtkUnstructuredGrid* grid, const char* name) {
  vtkDataArray* a = grid->GetCellData()->GetArray(name);
  EXPECT_NE(a, nullptr) << "no cell array " << name;
  return a;
}

Vec3 tuple3(vtkDataArray* a, vtkIdType i) {
  double t[3];
  a->GetTuple(i, t);
  return Vec3(t[0], t[1], t[2]);
}

Vec3 point(vtkPoints* points, vtkIdType i) {
  double p[3];
  points->GetPoint(i, p);
  return Vec3(p[0], p[1], p[2]);
}

// Divergence theorem over planar faces (fan triangles): positive when the faces
// are listed counter-clockwise from outside.
double volumeOfFaces(const std::vector<std::vector<Vec3>>& faces) {
  double v6 = 0;
  for (const auto& f : faces)
    for (std::size_t k = 1; k + 1 < f.size(); ++k) v6 += f[0].dot(f[k].cross(f[k + 1]));
  return v6 / 6;
}

// Faces of a standard 3D cell by its own face list (vtkCell3D::GetFacePoints).
std::vector<std::vector<Vec3>> facesOfCell(vtkCell* cell) {
  std::vector<std::vector<Vec3>> faces;
  auto* cell3d = dynamic_cast<vtkCell3D*>(cell);
  EXPECT_NE(cell3d, nullptr);
  if (!cell3d) return faces;
  for (int f = 0; f < cell3d->GetNumberOfFaces(); ++f) {
    const vtkIdType* local = nullptr;
    const vtkIdType n = cell3d->GetFacePoints(f, local);
    std::vector<Vec3> face;
    for (vtkIdType k = 0; k < n; ++k) face.push_back(point(cell->GetPoints(), local[k]));
    faces.push_back(face);
  }
  return faces;
}

// The volume VTK's cell-size filter reports: the cell's own tetrahedra, signed.
double volumeByTetrahedra(vtkCell* cell) {
  vtkNew<vtkIdList> ids;
  vtkNew<vtkPoints> pts;
  pts->SetDataTypeToDouble();  // the default float would cost 1e-7 of the volume
  cell->Triangulate(0, ids, pts);
  double v = 0;
  for (vtkIdType t = 0; t + 3 < pts->GetNumberOfPoints(); t += 4) {
    double p[4][3];
    for (int k = 0; k < 4; ++k) pts->GetPoint(t + k, p[k]);
    v += vtkTetra::ComputeVolume(p[0], p[1], p[2], p[3]);
  }
  return v;
}

std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) out.push_back(line);
  return out;
}

double cross2(const Eigen::Vector2d& a, const Eigen::Vector2d& b) { return a.x() * b.y() - a.y() * b.x(); }

// ----------------------------------------------------------------- the run

// A 150-cell disc, the recorder first in the engine list with period 5. Three
// warm-up steps (frame 0), three bonds broken by hand with their break records,
// twelve more steps (frames 5 and 10), velocities set by hand, and the end-of-run
// frame (15).
class VtkRecorderRun : public ::testing::Test {
 protected:
  void SetUp() override {
    options.specimen.mesh.targetCells = 150;
    options.strainRate = 4;
    test = buildCcnbdScene(scene, options);
    auto engine = std::make_unique<VtkRecorder>();
    engine->directory = dir.file("vtk");
    engine->baseName = "run";
    engine->period = kPeriod;
    recorder = engine.get();
    scene.engines.insert(scene.engines.begin(), std::move(engine));
    scene.invalidate();
    scene.prepare();

    for (int s = 0; s < 3; ++s) step();
    const int first = test.specimen.firstBond, count = test.specimen.bondCount;
    brokenBonds = {first, first + count / 2, first + count - 1};
    const std::array<BreakMode, 3> modes = {BreakMode::ModeI, BreakMode::ModeII, BreakMode::ModeI};
    for (int k = 0; k < 3; ++k) {
      Bond& b = scene.bonds.bonds[brokenBonds[k]];
      b.broken = true;
      BondBreak record;
      record.step = scene.clock.step;
      record.time = scene.clock.time;
      record.bond = brokenBonds[k];
      record.position = 0.5 * (scene.bodies[b.body1].position + scene.bodies[b.body2].position);
      record.strainNormal = 0.011 * (k + 1);
      record.strainTangential = 0.003 * (k + 1);
      record.mode = modes[k];
      scene.bonds.breaks.push_back(record);
    }
    for (int s = 0; s < 12; ++s) step();
    for (int k = 0; k < 3; ++k) {
      Body& b = scene.bodies[test.specimen.particleBodies[k * 40]];
      b.velocity = Vec3(1.5, -2.5, 0.25) * 1e-3 * (k + 1);
      b.angularVelocity = Vec3(0, 0, 3.0 * (k + 1));
    }
    frameTimes[scene.clock.step] = scene.clock.time;
    recorder->writeFrame(scene);
  }

  void step() {
    if (scene.clock.step % kPeriod == 0) {
      frameTimes[scene.clock.step] = scene.clock.time;
      if (scene.clock.step == 0)
        for (const Body& b : scene.bodies) firstFramePositions.push_back(b.position);
      if (scene.clock.step == 10) bodiesAtFrame10 = scene.bodies;
    }
    scene.step();
  }

  std::string file(int part, long step) const {
    return (fs::path(recorder->directory) / VtkRecorder::partFileName(part, step)).string();
  }
  std::string collection(const char* extension) const {
    return (fs::path(recorder->directory) / (recorder->baseName + extension)).string();
  }

  TempDir dir;
  CcnbdSceneOptions options;
  Scene scene;
  CcnbdScene test;
  VtkRecorder* recorder = nullptr;
  std::array<int, 3> brokenBonds{};
  std::map<long, double> frameTimes;  // step -> clock time when its frame was due
  std::vector<Vec3> firstFramePositions;
  std::vector<Body> bodiesAtFrame10;
};

TEST_F(VtkRecorderRun, WritesAFrameEveryPeriodAndAtTheEndAsCompressedAppendedXml) {
  ASSERT_EQ(recorder->name(), "VtkRecorder");
  ASSERT_EQ(recorder->frames().size(), 4u);
  const std::array<long, 4> steps = {0, 5, 10, 15};
  for (std::size_t k = 0; k < 4; ++k) {
    EXPECT_EQ(recorder->frames()[k].step, steps[k]);
    EXPECT_EQ(recorder->frames()[k].time, frameTimes.at(steps[k]));
    for (int part = 0; part < 4; ++part) {
      const std::string text = slurp(file(part, steps[k]));
      ASSERT_FALSE(text.empty()) << file(part, steps[k]);
      const std::string header = text.substr(0, text.find("<AppendedData"));
      EXPECT_NE(header.find("type=\"UnstructuredGrid\""), std::string::npos);
      EXPECT_NE(header.find("compressor=\"vtkZLibDataCompressor\""), std::string::npos);
      EXPECT_NE(header.find("format=\"appended\""), std::string::npos);
      EXPECT_EQ(header.find("format=\"ascii\""), std::string::npos);
      EXPECT_EQ(header.find("format=\"binary\""), std::string::npos);
      EXPECT_NE(text.find("<AppendedData encoding=\"raw\">"), std::string::npos);
    }
  }
  EXPECT_EQ(VtkRecorder::partFileName(0, 15), "particles_000000015.vtu");
  EXPECT_EQ(VtkRecorder::partFileName(3, 123456789), "walls_123456789.vtu");
  // Everything was renamed into place.
  for (const auto& entry : fs::directory_iterator(recorder->directory))
    EXPECT_NE(entry.path().extension(), ".tmp") << entry.path();
  // The end-of-run call right after a recorded step adds nothing.
  recorder->writeFrame(scene);
  recorder->run(scene);
  EXPECT_EQ(recorder->frames().size(), 4u);
}

TEST_F(VtkRecorderRun, ParticlesAreTheFreeBodiesWithTheirState) {
  std::vector<int> freeBodies;
  for (std::size_t i = 0; i < scene.bodies.size(); ++i)
    if (!scene.bodies[i].isFixed(kDofAll)) freeBodies.push_back(static_cast<int>(i));
  ASSERT_EQ(freeBodies.size(), test.specimen.particleBodies.size());
  std::vector<int> brokenAt(scene.bodies.size(), 0);
  for (int k : brokenBonds) {
    ++brokenAt[scene.bonds.bonds[k].body1];
    ++brokenAt[scene.bonds.bonds[k].body2];
  }

  auto grid = readGrid(file(0, 15));
  ASSERT_EQ(grid->GetNumberOfCells(), static_cast<vtkIdType>(freeBodies.size()));
  vtkDataArray* id = cellArray(grid, "id");
  vtkDataArray* displacement = cellArray(grid, "displacement");
  vtkDataArray* velocity = cellArray(grid, "velocity");
  vtkDataArray* angular = cellArray(grid, "angular_velocity");
  vtkDataArray* broken = cellArray(grid, "broken_bonds");
  ASSERT_TRUE(id && displacement && velocity && angular && broken);
  EXPECT_EQ(displacement->GetNumberOfComponents(), 3);
  long brokenSum = 0;
  for (vtkIdType c = 0; c < grid->GetNumberOfCells(); ++c) {
    EXPECT_EQ(grid->GetCellType(c), VTK_WEDGE);
    const int i = static_cast<int>(id->GetTuple1(c));
    ASSERT_EQ(i, freeBodies[c]);
    const Body& b = scene.bodies[i];
    EXPECT_EQ(tuple3(velocity, c), b.velocity) << "body " << i;
    EXPECT_EQ(tuple3(angular, c), b.angularVelocity) << "body " << i;
    EXPECT_EQ(tuple3(displacement, c), b.position - firstFramePositions[i]) << "body " << i;
    EXPECT_EQ(static_cast<int>(broken->GetTuple1(c)), brokenAt[i]) << "body " << i;
    brokenSum += static_cast<long>(broken->GetTuple1(c));
  }
  EXPECT_EQ(brokenSum, 6);
  // The hand-set velocities really are in the file, and the bodies did move.
  const int fast = test.specimen.particleBodies[80];
  const auto fastCell =
      static_cast<vtkIdType>(std::find(freeBodies.begin(), freeBodies.end(), fast) - freeBodies.begin());
  EXPECT_EQ(tuple3(velocity, fastCell), Vec3(1.5, -2.5, 0.25) * 3e-3);
  EXPECT_EQ(tuple3(angular, fastCell), Vec3(0, 0, 9.0));
  double moved = 0;
  for (vtkIdType c = 0; c < grid->GetNumberOfCells(); ++c) moved = std::max(moved, tuple3(displacement, c).norm());
  EXPECT_GT(moved, 0);

  // Frame 10 holds the state at the start of step 10.
  auto grid10 = readGrid(file(0, 10));
  ASSERT_EQ(grid10->GetNumberOfCells(), static_cast<vtkIdType>(freeBodies.size()));
  for (vtkIdType c = 0; c < grid10->GetNumberOfCells(); ++c) {
    const Body& b = bodiesAtFrame10[freeBodies[c]];
    EXPECT_EQ(tuple3(cellArray(grid10, "velocity"), c), b.velocity);
    EXPECT_EQ(tuple3(cellArray(grid10, "displacement"), c), b.position - firstFramePositions[freeBodies[c]]);
  }
  // Frame 0 is the reference: no displacement.
  auto grid0 = readGrid(file(0, 0));
  for (vtkIdType c = 0; c < grid0->GetNumberOfCells(); ++c)
    EXPECT_EQ(tuple3(cellArray(grid0, "displacement"), c), Vec3::Zero());
}

// The sharp dilation gives back the meshed cell: each wedge is its triangle
// extruded by B, ordered as vtkWedge expects (positive volume by its own
// tetrahedra and by its outward face list).
TEST_F(VtkRecorderRun, WedgesAreTheMeshedPrisms) {
  const TriangleMesh& mesh = test.specimen.mesh;
  const double B = options.specimen.geometry.thickness;
  std::map<int, int> triangleOf;
  for (std::size_t t = 0; t < test.specimen.particleBodies.size(); ++t)
    triangleOf[test.specimen.particleBodies[t]] = static_cast<int>(t);

  auto grid = readGrid(file(0, 15));
  vtkDataArray* id = cellArray(grid, "id");
  ASSERT_TRUE(id);
  ASSERT_EQ(grid->GetNumberOfCells(), static_cast<vtkIdType>(mesh.triangles.size()));
  double worst = 0;
  for (vtkIdType c = 0; c < grid->GetNumberOfCells(); ++c) {
    const auto& tri = mesh.triangles[triangleOf.at(static_cast<int>(id->GetTuple1(c)))];
    const double area =
        0.5 * cross2(mesh.points[tri[1]] - mesh.points[tri[0]], mesh.points[tri[2]] - mesh.points[tri[0]]);
    const double expected = area * B;
    vtkCell* cell = grid->GetCell(c);
    ASSERT_EQ(cell->GetCellType(), VTK_WEDGE);
    const double byTetrahedra = volumeByTetrahedra(cell);
    const double byFaces = volumeOfFaces(facesOfCell(cell));
    EXPECT_NEAR(byTetrahedra, expected, 1e-9 * expected) << "cell " << c;
    EXPECT_NEAR(byFaces, expected, 1e-9 * expected) << "cell " << c;
    worst = std::max({worst, std::abs(byTetrahedra / expected - 1), std::abs(byFaces / expected - 1)});
    // vtkWedge's documented convention: the right-hand normal of (0, 1, 2)
    // points away from (3, 4, 5).
    std::array<Vec3, 6> p;
    for (int k = 0; k < 6; ++k) p[k] = point(cell->GetPoints(), k);
    const Vec3 normal = (p[1] - p[0]).cross(p[2] - p[0]);
    EXPECT_LT(normal.dot((p[3] + p[4] + p[5] - p[0] - p[1] - p[2]) / 3), 0) << "cell " << c;
    // Planar motion: the prism still spans the thickness.
    double zMin = INFINITY, zMax = -INFINITY;
    for (const Vec3& q : p) zMin = std::min(zMin, q.z()), zMax = std::max(zMax, q.z());
    EXPECT_NEAR(zMax - zMin, B, 1e-9 * B);
  }
  std::printf("[ figures ] wedge volume / (triangle area x B): worst relative deviation %.3g\n", worst);
}

TEST_F(VtkRecorderRun, WallsAreThePlatensAsHexahedra) {
  auto grid = readGrid(file(3, 15));
  ASSERT_EQ(grid->GetNumberOfCells(), 2);
  vtkDataArray* id = cellArray(grid, "id");
  vtkDataArray* velocity = cellArray(grid, "velocity");
  ASSERT_TRUE(id && velocity);
  EXPECT_EQ(grid->GetCellData()->GetArray("displacement"), nullptr);
  const std::array<int, 2> platens = {test.topPlaten < test.bottomPlaten ? test.topPlaten : test.bottomPlaten,
                                      test.topPlaten < test.bottomPlaten ? test.bottomPlaten : test.topPlaten};
  for (vtkIdType c = 0; c < 2; ++c) {
    const int i = static_cast<int>(id->GetTuple1(c));
    EXPECT_EQ(i, platens[c]);
    const Body& b = scene.bodies[i];
    EXPECT_EQ(tuple3(velocity, c), b.velocity);
    EXPECT_GT(std::abs(b.velocity.y()), 0);  // the platens are closing
    vtkCell* cell = grid->GetCell(c);
    ASSERT_EQ(cell->GetCellType(), VTK_HEXAHEDRON);
    EXPECT_FALSE(static_cast<vtkHexahedron*>(cell)->IsInsideOut());
    // The sharp sphero-box: each core half extent grows by the sweep radius.
    const Shape& s = scene.shapes[b.shape];
    Vec3 lo = s.vertices[0], hi = s.vertices[0];
    for (const Vec3& v : s.vertices) lo = lo.cwiseMin(v), hi = hi.cwiseMax(v);
    const Vec3 sides = (hi - lo).array() + 2 * s.sweepRadius;
    const double expected = sides.prod();
    EXPECT_NEAR(volumeOfFaces(facesOfCell(cell)), expected, 1e-9 * expected);
    EXPECT_NEAR(volumeByTetrahedra(cell), expected, 1e-9 * expected);
  }
}

TEST_F(VtkRecorderRun, BondsAreLinesWithStrainsStateAndMode) {
  auto grid = readGrid(file(1, 15));
  const auto& bonds = scene.bonds.bonds;
  ASSERT_EQ(grid->GetNumberOfCells(), static_cast<vtkIdType>(bonds.size()));
  vtkDataArray* bond = cellArray(grid, "bond");
  vtkDataArray* epsN = cellArray(grid, "eps_n");
  vtkDataArray* epsT = cellArray(grid, "eps_t");
  vtkDataArray* intact = cellArray(grid, "intact");
  vtkDataArray* mode = cellArray(grid, "mode");
  vtkDataArray* mechanism = cellArray(grid, "mechanism");
  vtkDataArray* state = cellArray(grid, "state");
  ASSERT_TRUE(bond && epsN && epsT && intact && mode && mechanism && state);
  std::map<int, int> expectedMode = {{brokenBonds[0], 1}, {brokenBonds[1], 2}, {brokenBonds[2], 1}};
  double strained = 0;
  for (vtkIdType k = 0; k < grid->GetNumberOfCells(); ++k) {
    ASSERT_EQ(grid->GetCellType(k), VTK_LINE);
    EXPECT_EQ(static_cast<int>(bond->GetTuple1(k)), k);
    const Bond& b = bonds[k];
    vtkCell* line = grid->GetCell(k);
    EXPECT_EQ(point(line->GetPoints(), 0), scene.bodies[b.body1].position);
    EXPECT_EQ(point(line->GetPoints(), 1), scene.bodies[b.body2].position);
    EXPECT_EQ(epsN->GetTuple1(k), b.strainNormal);
    EXPECT_EQ(epsT->GetTuple1(k), b.strainTangential);
    EXPECT_EQ(static_cast<int>(intact->GetTuple1(k)), b.broken ? 0 : 1);
    const auto m = expectedMode.find(static_cast<int>(k));
    EXPECT_EQ(static_cast<int>(mode->GetTuple1(k)), m == expectedMode.end() ? 0 : m->second) << "bond " << k;
    // The paper's law records no mechanism: the state is its mode (1 tension, 2 shear), 0 intact.
    EXPECT_EQ(static_cast<int>(mechanism->GetTuple1(k)), 0) << "bond " << k;
    EXPECT_EQ(static_cast<int>(state->GetTuple1(k)), m == expectedMode.end() ? 0 : m->second) << "bond " << k;
    strained = std::max(strained, std::abs(b.strainNormal));
  }
  EXPECT_GT(strained, 0);  // the disc is loaded, so the comparison compares numbers
  EXPECT_EQ(scene.bonds.intactCount(), static_cast<long>(bonds.size()) - 3);
}

TEST_F(VtkRecorderRun, CracksArePolygonsOnTheBondMidPlaneWithTheirBreakRecord) {
  auto before = readGrid(file(2, 0));  // no broken bond yet: a valid empty dataset
  EXPECT_EQ(before->GetNumberOfCells(), 0);
  EXPECT_NE(before->GetCellData()->GetArray("break_time"), nullptr);

  auto grid = readGrid(file(2, 15));
  ASSERT_EQ(grid->GetNumberOfCells(), 3);
  vtkDataArray* bond = cellArray(grid, "bond");
  vtkDataArray* time = cellArray(grid, "break_time");
  vtkDataArray* step = cellArray(grid, "break_step");
  vtkDataArray* mode = cellArray(grid, "mode");
  vtkDataArray* epsN = cellArray(grid, "eps_n");
  vtkDataArray* epsT = cellArray(grid, "eps_t");
  ASSERT_TRUE(bond && time && step && mode && epsN && epsT);
  std::array<int, 3> sorted = brokenBonds;
  std::sort(sorted.begin(), sorted.end());
  for (vtkIdType c = 0; c < 3; ++c) {
    ASSERT_EQ(grid->GetCellType(c), VTK_POLYGON);
    const int k = static_cast<int>(bond->GetTuple1(c));
    EXPECT_EQ(k, sorted[c]);
    const BondBreak* record = nullptr;
    for (const BondBreak& r : scene.bonds.breaks)
      if (r.bond == k) record = &r;
    ASSERT_NE(record, nullptr);
    EXPECT_EQ(time->GetTuple1(c), record->time);
    EXPECT_EQ(static_cast<long>(step->GetTuple1(c)), record->step);
    EXPECT_EQ(static_cast<int>(mode->GetTuple1(c)), static_cast<int>(record->mode));
    EXPECT_EQ(static_cast<int>(cellArray(grid, "state")->GetTuple1(c)), static_cast<int>(record->mode));
    EXPECT_EQ(static_cast<int>(cellArray(grid, "mechanism")->GetTuple1(c)), 0);
    EXPECT_EQ(epsN->GetTuple1(c), record->strainNormal);
    EXPECT_EQ(epsT->GetTuple1(c), record->strainTangential);

    // face1 of body1 lifted by r: r outside body1's core face, and (the bond
    // being 2r long and barely strained) about r outside body2's core face too.
    const Bond& b = scene.bonds.bonds[k];
    const Body& body1 = scene.bodies[b.body1];
    const Body& body2 = scene.bodies[b.body2];
    const Shape& s1 = scene.shapes[body1.shape];
    const Shape& s2 = scene.shapes[body2.shape];
    const Face& f1 = s1.faces[b.face1];
    const Face& f2 = s2.faces[b.face2];
    const Vec3 n1 = body1.orientation * f1.normal, n2 = body2.orientation * f2.normal;
    const Vec3 on1 = body1.position + body1.orientation * s1.vertices[f1.vertices[0]];
    const Vec3 on2 = body2.position + body2.orientation * s2.vertices[f2.vertices[0]];
    vtkCell* polygon = grid->GetCell(c);
    ASSERT_EQ(polygon->GetNumberOfPoints(), static_cast<vtkIdType>(f1.vertices.size()));
    for (vtkIdType q = 0; q < polygon->GetNumberOfPoints(); ++q) {
      const Vec3 p = point(polygon->GetPoints(), q);
      const Vec3 expected = body1.position + body1.orientation * s1.vertices[f1.vertices[q]] + s1.sweepRadius * n1;
      EXPECT_LT((p - expected).norm(), 1e-12);
      EXPECT_NEAR(n1.dot(p - on1), s1.sweepRadius, 1e-9 * s1.sweepRadius);
      EXPECT_NEAR(n2.dot(p - on2), s2.sweepRadius, 1e-2 * s2.sweepRadius);
    }
  }
}

// Parses the .pvd with VTK's XML parser and returns its DataSet elements.
std::vector<std::map<std::string, std::string>> pvdDataSets(const std::string& path) {
  vtkNew<vtkXMLDataParser> parser;
  parser->SetFileName(path.c_str());
  EXPECT_EQ(parser->Parse(), 1) << path;
  vtkXMLDataElement* root = parser->GetRootElement();
  std::vector<std::map<std::string, std::string>> out;
  if (!root) return out;
  EXPECT_STREQ(root->GetName(), "VTKFile");
  EXPECT_STREQ(root->GetAttribute("type"), "Collection");
  vtkXMLDataElement* collection = root->FindNestedElementWithName("Collection");
  EXPECT_NE(collection, nullptr);
  if (!collection) return out;
  for (int i = 0; i < collection->GetNumberOfNestedElements(); ++i) {
    vtkXMLDataElement* e = collection->GetNestedElement(i);
    EXPECT_STREQ(e->GetName(), "DataSet");
    std::map<std::string, std::string> attributes;
    for (int a = 0; a < e->GetNumberOfAttributes(); ++a) attributes[e->GetAttributeName(a)] = e->GetAttributeValue(a);
    out.push_back(attributes);
  }
  return out;
}

const std::array<const char*, 4> kNames = {"particles", "bonds", "cracks", "walls"};

// The ParaView state beside the collection: well-formed XML whose reader
// opens this run's own .pvd at its last frame, every proxy it refers to
// defined in it, each part coloured by an array its file holds, and the
// displacement scale topped at the frame's largest displacement.
TEST_F(VtkRecorderRun, TheParaviewStateOpensTheLastFrameOfThisRun) {
  const std::string state = collection(".pvsm");
  auto attribute = [](vtkXMLDataElement* e, const char* name) {
    const char* v = e->GetAttribute(name);
    return std::string(v ? v : "");
  };
  vtkNew<vtkXMLDataParser> parser;
  parser->SetFileName(state.c_str());
  ASSERT_EQ(parser->Parse(), 1) << state;
  vtkXMLDataElement* root = parser->GetRootElement();
  ASSERT_NE(root, nullptr);
  EXPECT_STREQ(root->GetName(), "GenericParaViewApplication");
  vtkXMLDataElement* manager = root->FindNestedElementWithName("ServerManagerState");
  ASSERT_NE(manager, nullptr);

  std::map<std::string, vtkXMLDataElement*> proxies;  // id -> <Proxy>
  std::vector<std::string> referenced;
  for (int i = 0; i < manager->GetNumberOfNestedElements(); ++i) {
    vtkXMLDataElement* e = manager->GetNestedElement(i);
    if (std::string(e->GetName()) == "Proxy") {
      EXPECT_TRUE(proxies.emplace(attribute(e, "id"), e).second) << "id " << attribute(e, "id") << " twice";
      for (int p = 0; p < e->GetNumberOfNestedElements(); ++p) {
        vtkXMLDataElement* property = e->GetNestedElement(p);
        for (int v = 0; v < property->GetNumberOfNestedElements(); ++v)
          if (std::string(property->GetNestedElement(v)->GetName()) == "Proxy")
            referenced.push_back(attribute(property->GetNestedElement(v), "value"));
      }
    } else if (std::string(e->GetName()) == "ProxyCollection") {
      for (int k = 0; k < e->GetNumberOfNestedElements(); ++k)
        referenced.push_back(attribute(e->GetNestedElement(k), "id"));
    }
  }
  for (const std::string& id : referenced) EXPECT_TRUE(proxies.count(id)) << "proxy " << id << " is not defined";

  // The value(s) of a proxy's property, by type.
  auto values = [&](const char* type, const char* name) {
    std::vector<std::string> out;
    for (const auto& [id, e] : proxies) {
      if (attribute(e, "type") != type) continue;
      for (int p = 0; p < e->GetNumberOfNestedElements(); ++p) {
        vtkXMLDataElement* property = e->GetNestedElement(p);
        if (attribute(property, "name") != name) continue;
        for (int v = 0; v < property->GetNumberOfNestedElements(); ++v)
          out.push_back(attribute(property->GetNestedElement(v), "value"));
      }
    }
    return out;
  };
  const std::vector<std::string> opened = values("PVDReader", "FileName");
  ASSERT_EQ(opened.size(), 1u);
  EXPECT_EQ(opened[0], fs::absolute(collection(".pvd")).lexically_normal().string());
  EXPECT_TRUE(fs::path(opened[0]).is_absolute());
  const double last = recorder->frames().back().time;
  EXPECT_EQ(std::stod(values("RenderView", "ViewTime").at(0)), last);
  EXPECT_EQ(std::stod(values("TimeKeeper", "Time").at(0)), last);
  EXPECT_EQ(std::stod(values("AnimationScene", "AnimationTime").at(0)), last);
  EXPECT_EQ(values("ExtractBlock", "Selectors"),
            (std::vector<std::string>{"/Root/particles", "/Root/bonds", "/Root/cracks", "/Root/walls"}));

  // Each part's colour array is in its file at the last frame; the walls are one colour.
  const std::vector<std::string> colours = values("UnstructuredGridRepresentation", "ColorArrayName");
  ASSERT_EQ(colours.size(), 3u * 5u);
  const std::array<const char*, 3> expected = {"displacement", "state", "state"};
  for (int part = 0; part < 3; ++part) {
    EXPECT_EQ(colours[5 * part + 4], expected[part]) << kNames[part];
    auto grid = readGrid(file(part, 15));
    EXPECT_NE(grid->GetCellData()->GetArray(expected[part]), nullptr) << kNames[part];
  }
  double largest = 0;
  for (std::size_t i = 0; i < scene.bodies.size(); ++i)
    if (!scene.bodies[i].isFixed(kDofAll))
      largest = std::max(largest, (scene.bodies[i].position - firstFramePositions[i]).norm());
  const std::vector<std::string> points = values("PVLookupTable", "RGBPoints");
  ASSERT_EQ(points.size(), 8u);
  EXPECT_GT(largest, 0);
  EXPECT_EQ(std::stod(points[4]), largest);
}

// The collections list exactly `steps`, in order, with the recorded times.
void expectCollectionsList(const VtkRecorder& recorder, const std::vector<long>& steps) {
  ASSERT_EQ(recorder.frames().size(), steps.size());
  const fs::path dir(recorder.directory);
  const auto sets = pvdDataSets((dir / (recorder.baseName + ".pvd")).string());
  ASSERT_EQ(sets.size(), 4 * steps.size());
  for (std::size_t k = 0; k < steps.size(); ++k) {
    ASSERT_EQ(recorder.frames()[k].step, steps[k]);
    for (int part = 0; part < 4; ++part) {
      const auto& s = sets[4 * k + part];
      EXPECT_EQ(std::stod(s.at("timestep")), recorder.frames()[k].time);
      EXPECT_EQ(s.at("part"), std::to_string(part));
      EXPECT_EQ(s.at("name"), kNames[part]);
      EXPECT_EQ(s.at("file"), VtkRecorder::partFileName(part, steps[k]));
      EXPECT_TRUE(fs::exists(dir / s.at("file"))) << s.at("file");
    }
  }
  const auto visit = lines(slurp((dir / (recorder.baseName + ".visit")).string()));
  ASSERT_EQ(visit.size(), 1 + 5 * steps.size());
  EXPECT_EQ(visit[0], "!NBLOCKS 4");
  for (std::size_t k = 0; k < steps.size(); ++k) {
    const std::string& timeLine = visit[1 + 5 * k];
    ASSERT_EQ(timeLine.rfind("!TIME ", 0), 0u) << timeLine;
    EXPECT_EQ(std::stod(timeLine.substr(6)), recorder.frames()[k].time);
    for (int part = 0; part < 4; ++part) EXPECT_EQ(visit[2 + 5 * k + part], VtkRecorder::partFileName(part, steps[k]));
  }
}

TEST_F(VtkRecorderRun, CollectionsListEveryFrameInStepOrder) {
  expectCollectionsList(*recorder, {0, 5, 10, 15});
  for (const auto& [step, time] : frameTimes) {
    const auto& frames = recorder->frames();
    const auto f =
        std::find_if(frames.begin(), frames.end(), [s = step](const VtkRecorder::Frame& x) { return x.step == s; });
    ASSERT_NE(f, frames.end()) << step;
    EXPECT_EQ(f->time, time);
  }
}

// A restored checkpoint goes back to an earlier step: its frames replace the
// listed ones from that step on, so nothing is listed twice or out of order.
TEST_F(VtkRecorderRun, AFrameAtAnEarlierStepDropsTheLaterOnes) {
  recorder->prepare(scene);  // a restored scene is prepared again: the list stays
  ASSERT_EQ(recorder->frames().size(), 4u);

  scene.clock.step = 5;
  scene.clock.time = frameTimes.at(5);
  recorder->writeFrame(scene);
  expectCollectionsList(*recorder, {0, 5});
  scene.clock.step = 7;
  scene.clock.time = frameTimes.at(5) + 2 * scene.clock.dt;
  recorder->run(scene);
  expectCollectionsList(*recorder, {0, 5, 7});
  // Displacements still count from frame 0.
  auto grid = readGrid(file(0, 7));
  const int body = static_cast<int>(cellArray(grid, "id")->GetTuple1(0));
  EXPECT_EQ(tuple3(cellArray(grid, "displacement"), 0), scene.bodies[body].position - firstFramePositions[body]);

  // A fresh recorder on the same directory starts its own series, displacements from its first frame.
  VtkRecorder fresh;
  fresh.directory = recorder->directory;
  fresh.baseName = recorder->baseName;
  fresh.prepare(scene);
  fresh.writeFrame(scene);
  expectCollectionsList(fresh, {7});
  grid = readGrid(file(0, 7));
  EXPECT_EQ(tuple3(cellArray(grid, "displacement"), 0), Vec3::Zero());

  // Back to before every listed frame: one frame left, the new reference.
  scene.clock.step = 0;
  scene.clock.time = 0;
  recorder->writeFrame(scene);
  expectCollectionsList(*recorder, {0});
  grid = readGrid(file(0, 0));
  for (vtkIdType c = 0; c < grid->GetNumberOfCells(); ++c)
    EXPECT_EQ(tuple3(cellArray(grid, "displacement"), c), Vec3::Zero());
}

// ----------------------------------------------------- other shapes, errors

// Shapes other than prisms and boxes become VTK polyhedra. Tetrahedra and the
// regular octahedron have an insphere, so moving every face out by r is the
// homothety about its centre: V' = V (1 + r / rho)^3 with rho = 3 V / A. The
// octahedron's vertices join four faces (the least-squares corners).
TEST(VtkRecorder, OtherShapesArePolyhedraDilatedWithSharpCorners) {
  TempDir dir;
  Scene scene;
  const int material = scene.addMaterial(Material{});
  const double a = 2e-3, r = 2e-4;
  const int octahedron =
      scene.addShape(convexHullShape({{a, 0, 0}, {-a, 0, 0}, {0, a, 0}, {0, -a, 0}, {0, 0, a}, {0, 0, -a}}, r));
  const int tetrahedron = scene.addShape(convexHullShape({{0, 0, 0}, {3 * a, 0, 0}, {0, 2 * a, 0}, {0, 0, a}}, r));
  scene.addBody(octahedron, material, Vec3(0.01, 0, 0), Quat(Eigen::AngleAxisd(0.3, Vec3(1, 2, 3).normalized())));
  scene.addBody(tetrahedron, material, Vec3(-0.01, 0.002, 0), Quat(Eigen::AngleAxisd(1.1, Vec3::UnitY())));
  scene.clock.step = 42;
  scene.clock.time = 1.25e-3;

  VtkRecorder recorder;
  recorder.directory = (dir.path / "out" / "nested").string();  // created on demand
  recorder.writeFrame(scene);
  auto reader = vtkSmartPointer<vtkXMLUnstructuredGridReader>::New();
  reader->SetFileName((dir.path / "out" / "nested" / "particles_000000042.vtu").c_str());
  reader->Update();
  vtkUnstructuredGrid* grid = reader->GetOutput();
  ASSERT_EQ(grid->GetNumberOfCells(), 2);
  for (vtkIdType c = 0; c < 2; ++c) {
    ASSERT_EQ(grid->GetCellType(c), VTK_POLYHEDRON);
    const Shape& s = scene.shapes[scene.bodies[c].shape];
    vtkIdType nfaces = 0;
    const vtkIdType* stream = nullptr;
    grid->GetFaceStream(c, nfaces, stream);
    ASSERT_EQ(nfaces, static_cast<vtkIdType>(s.faces.size()));
    std::vector<std::vector<Vec3>> faces;
    for (vtkIdType f = 0, at = 0; f < nfaces; ++f) {
      std::vector<Vec3> face;
      const vtkIdType n = stream[at++];
      for (vtkIdType k = 0; k < n; ++k) face.push_back(point(grid->GetPoints(), stream[at++]));
      faces.push_back(face);
    }
    const CoreMeasures core = coreMeasures(s);
    const double rho = 3 * core.volume / core.area;
    const double expected = core.volume * std::pow(1 + r / rho, 3);
    EXPECT_NEAR(volumeOfFaces(faces), expected, 1e-9 * expected) << "cell " << c;
  }
  EXPECT_EQ(scene.shapes[octahedron].faces.size(), 8u);
  // No walls, bonds or cracks: valid empty datasets.
  for (const char* empty : {"walls_000000042.vtu", "bonds_000000042.vtu", "cracks_000000042.vtu"}) {
    auto g = readGrid((dir.path / "out" / "nested" / empty).string());
    EXPECT_EQ(g->GetNumberOfCells(), 0) << empty;
  }
  ASSERT_EQ(recorder.frames().size(), 1u);
  EXPECT_EQ(recorder.frames()[0].step, 42);
  EXPECT_EQ(recorder.frames()[0].time, 1.25e-3);
  EXPECT_TRUE(fs::exists(dir.path / "out" / "nested" / "dsem.pvd"));
  EXPECT_TRUE(fs::exists(dir.path / "out" / "nested" / "dsem.visit"));
}

TEST(VtkRecorder, PrepareChecksItsParameters) {
  Scene scene;
  VtkRecorder recorder;
  EXPECT_NO_THROW(recorder.prepare(scene));
  recorder.period = 0;
  EXPECT_THROW(recorder.prepare(scene), std::invalid_argument);
  recorder.period = 3;
  recorder.directory.clear();
  EXPECT_THROW(recorder.prepare(scene), std::invalid_argument);
  recorder.directory = "vtk";
  recorder.baseName.clear();
  EXPECT_THROW(recorder.prepare(scene), std::invalid_argument);
}

// VTK reports its own errors on stderr; this keeps the expected ones quiet.
struct QuietVtk {
  QuietVtk() { vtkObject::GlobalWarningDisplayOff(); }
  ~QuietVtk() { vtkObject::GlobalWarningDisplayOn(); }
};

TEST(VtkRecorder, WriteErrorsNameThePathAndRecordNothing) {
  TempDir dir;
  Scene scene;
  const int material = scene.addMaterial(Material{});
  scene.addBody(scene.addShape(boxShape(Vec3(1e-3, 1e-3, 1e-3), 1e-4)), material, Vec3::Zero());

  VtkRecorder recorder;
  recorder.directory = dir.file("a-file");
  std::ofstream(recorder.directory) << "not a directory";
  try {
    recorder.writeFrame(scene);
    ADD_FAILURE() << "a regular file was accepted as the output directory";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(recorder.directory), std::string::npos) << e.what();
  }

  recorder.directory = dir.file("vtk");
  const fs::path blocked = fs::path(recorder.directory) / (VtkRecorder::partFileName(0, 0) + ".tmp");
  fs::create_directories(blocked);  // the temporary file cannot be created
  {
    QuietVtk quiet;
    try {
      recorder.writeFrame(scene);
      ADD_FAILURE() << "the write did not fail";
    } catch (const std::runtime_error& e) {
      EXPECT_NE(std::string(e.what()).find(blocked.string()), std::string::npos) << e.what();
    }
  }
  EXPECT_TRUE(recorder.frames().empty());
  EXPECT_FALSE(fs::exists(fs::path(recorder.directory) / "dsem.pvd"));
  fs::remove(blocked);
  recorder.writeFrame(scene);
  EXPECT_EQ(recorder.frames().size(), 1u);
}

}  // namespace
