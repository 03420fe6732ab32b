// The compiled part of the Python module `dsem` (python/dsem/__init__.py is
// the rest): a scene built by a command's own flag parser or loaded from a
// file, run by the command line's own driver (apps/SceneRun), its engines'
// scene-file fields read and set by name, its state as NumPy arrays.
//
// Views and copies: positions, velocities, angular velocities and
// orientations are read-only views into the scene's bodies (strided over the
// Body records, no copy), valid while the Scene object lives and no body is
// added; bonds, contacts and the history are copies.
#include "apps/Commands.hpp"
#include "apps/SceneRun.hpp"
#include "io/EngineRegistry.hpp"
#include "io/SceneArchive.hpp"
#include "scene/Scene.hpp"

#include <pybind11/functional.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <array>
#include <csignal>
#include <mutex>
#include <signal.h>
#include <thread>
#include <filesystem>
#include <optional>
#include <random>
#include <string>
#include <type_traits>
#include <typeinfo>
#include <vector>

namespace py = pybind11;
namespace fs = std::filesystem;
using namespace dsem;
using namespace pybind11::literals;

namespace {

// Calls f(engine as its exact registered type); false for a type not registered.
template <class F>
bool withExactType(Engine& e, F&& f) {
#define DSEM_WITH_TYPE(Type, version)                               \
  if (auto* typed = dynamic_cast<Type*>(&e); typed && typeid(e) == typeid(Type)) { \
    f(*typed);                                                      \
    return true;                                                    \
  }
  DSEM_ENGINE_TYPES(DSEM_WITH_TYPE)
#undef DSEM_WITH_TYPE
  return false;
}

template <class T>
struct IsVector : std::false_type {};
template <class T, class A>
struct IsVector<std::vector<T, A>> : std::is_arithmetic<T> {};

// The field types Python reads and sets; the rest (frames, rows, internal
// records) are internal state, read-only through the arrays or not at all.
template <class T>
constexpr bool kPlainField =
    std::is_arithmetic_v<T> || std::is_same_v<T, std::string> || std::is_same_v<T, Vec3> || IsVector<T>::value;

// A visitor of an engine's fields(): lists their names, or reads or sets one.
struct FieldVisitor {
  enum class Action { List, Get, Set } action = Action::List;
  std::string wanted;
  py::object value;  // Get: the result; Set: the new value
  std::vector<std::string> names;
  bool found = false, plain = false;

  template <class T>
  FieldVisitor& operator()(const std::string& name, T& field) {
    if (action == Action::List) {
      names.push_back(name);
      return *this;
    }
    if (found || name != wanted) return *this;
    found = true;
    if constexpr (std::is_same_v<T, Vec3>) {
      plain = true;
      if (action == Action::Get) {
        value = py::make_tuple(field.x(), field.y(), field.z());
      } else {
        const auto v = value.cast<std::array<double, 3>>();
        field = Vec3(v[0], v[1], v[2]);
      }
    } else if constexpr (kPlainField<T>) {
      plain = true;
      if (action == Action::Get)
        value = py::cast(field);
      else
        field = value.cast<T>();
    }
    return *this;
  }
  template <class T>
  FieldVisitor& since(unsigned, const char* name, T& field) {
    return (*this)(name, field);
  }
  FieldVisitor& maybeNonFinite(const std::string& name, double& field) { return (*this)(name, field); }
};

class PyScene;

// One engine of a scene, by its place in the list.
// Whether a run of this scene is going on, and on which thread (its callback's).
struct RunState {
  bool running = false;
  std::thread::id thread;
  // Changes are refused during a run (the driver holds the engines); reads
  // only from the run's own callback, which holds the GIL.
  void check(bool change) const {
    if (!running) return;
    if (change) throw std::runtime_error("the scene is running: change it before run() or after it returns");
    if (std::this_thread::get_id() != thread)
      throw std::runtime_error("the scene is running on another thread: read it from the run's callback");
  }
};

// One engine of a scene, found by identity (its place in the list moves as
// engines are inserted or removed, or a run adds its VtkRecorder).
struct PyEngine {
  std::shared_ptr<Scene> scene;
  const Engine* identity = nullptr;
  std::shared_ptr<RunState> state;

  Engine& engine() const {
    for (auto& e : scene->engines)
      if (e.get() == identity) return *e;
    throw py::index_error("the engine is no longer in the scene's list");
  }
  std::string type() const { return engine().name(); }
  FieldVisitor visit(FieldVisitor v) const {
    if (v.action != FieldVisitor::Action::List && v.wanted == "period") {
      v.found = v.plain = true;
      if (v.action == FieldVisitor::Action::Get)
        v.value = py::cast(engine().period);
      else
        engine().period = v.value.cast<long>();
      return v;
    }
    if (v.action == FieldVisitor::Action::List) v.names.push_back("period");
    withExactType(engine(), [&](auto& typed) { typed.fields(v); });
    return v;
  }
  std::vector<std::string> fieldNames() const { return visit({}).names; }
  py::object get(const std::string& name) const {
    state->check(false);
    FieldVisitor v;
    v.action = FieldVisitor::Action::Get;
    v.wanted = name;
    v = visit(v);
    if (!v.found) throw py::key_error(type() + " has no field '" + name + "'");
    if (!v.plain) throw py::type_error(type() + "." + name + " is internal state, not readable from Python");
    return v.value;
  }
  // Sets a field and applies the scene-file reader's checks; a refused value
  // is put back, and the message is the reader's.
  void set(const std::string& name, const py::object& value) {
    state->check(true);
    const py::object old = get(name);
    FieldVisitor v;
    v.action = FieldVisitor::Action::Set;
    v.wanted = name;
    v.value = value;
    try {
      visit(v);
      engine().checkParameters(scene.get());
    } catch (const py::cast_error&) {
      v.value = old;
      visit(v);
      throw py::type_error(type() + "." + name + ": " + std::string(py::str(value.get_type())) +
                           " is not its type (it holds " + std::string(py::str(old.get_type())) + ")");
    } catch (const ParameterError& e) {
      v.value = old;
      visit(v);
      throw py::value_error(e.what());
    }
    scene->invalidate();
  }
};

// A read-only strided view of one Vec3 member (or a quaternion's four
// coefficients) of every body.
template <int Width>
py::array bodyView(const std::shared_ptr<Scene>& scene, const double* first, py::handle owner) {
  const auto n = static_cast<py::ssize_t>(scene->bodies.size());
  py::array_t<double> a({n, static_cast<py::ssize_t>(Width)},
                        {static_cast<py::ssize_t>(sizeof(Body)), static_cast<py::ssize_t>(sizeof(double))},
                        n > 0 ? first : nullptr, owner);
  a.attr("setflags")("write"_a = false);
  return a;
}

struct RunRequest {
  std::optional<double> untilLoad;
  bool untilFailure = false;
  std::optional<long> steps;
  py::object callback = py::none();
  long every = 1000;
  std::string out;
  bool vtk = false, pictures = false, quiet = true;
};

class PyScene {
 public:
  explicit PyScene(std::unique_ptr<Scene> s) : scene_(std::move(s)) {}
  std::shared_ptr<Scene> scene_;
  std::shared_ptr<RunState> state_ = std::make_shared<RunState>();

  long step() const { return scene_->clock.step; }
  double time() const { return scene_->clock.time; }
  double dt() const { return scene_->clock.dt; }
  py::dict info() const { return py::cast(scene_->info); }
  std::size_t bodyCount() const { return scene_->bodies.size(); }

  void save(const std::string& path) const {
    state_->check(false);
    sceneFormatOf(path);  // a name it cannot write is refused before anything is written
    saveScene(*scene_, path);
  }
  py::list engines() const {
    py::list out;
    state_->check(false);
    for (const auto& e : scene_->engines) out.append(PyEngine{scene_, e.get(), state_});
    return out;
  }
  PyEngine insertEngine(std::size_t index, const std::string& type) {
    state_->check(true);
    auto e = makeEngine(type);
    if (!e) throw py::value_error("no engine type '" + type + "' (dsem.engine_types() lists them)");
    if (index > scene_->engines.size()) throw py::index_error("index past the end of the engine list");
    const Engine* identity = e.get();
    scene_->engines.insert(scene_->engines.begin() + static_cast<long>(index), std::move(e));
    scene_->invalidate();
    return PyEngine{scene_, identity, state_};
  }
  void removeEngine(std::size_t index) {
    state_->check(true);
    if (index >= scene_->engines.size()) throw py::index_error("no engine at that index");
    scene_->engines.erase(scene_->engines.begin() + static_cast<long>(index));
    scene_->invalidate();
  }

  py::dict run(const RunRequest& r);
  py::dict bonds() const;
  py::dict contacts() const;
  py::dict history() const;
};

// Runs through the command line's driver (apps/SceneRun.hpp), into `out` or
// a private folder removed afterwards: the same stop rules, the same bits as
// `dsem run`. The GIL is released while it steps; the callback takes it.
// One run at a time in this process: the driver's stop flags and signal
// handlers are the process's.
std::mutex runMutex;

py::dict PyScene::run(const RunRequest& r) {
  state_->check(true);
  if (r.every < 1) throw py::value_error("every must be >= 1 (got " + std::to_string(r.every) + ")");
  if (r.untilLoad && !(*r.untilLoad > 0)) throw py::value_error("until_load must be > 0 newtons");
  if (r.steps && *r.steps < 1) throw py::value_error("steps must be >= 1");
  if (r.untilLoad && r.untilFailure) throw py::value_error("give until_load or until_failure, not both");
  cli::SceneRunOptions o;
  const bool temporary = r.out.empty();
  if (temporary) {
    std::random_device seed;
    o.out = (fs::temp_directory_path() / ("dsem-py-" + std::to_string(seed()) + std::to_string(seed()))).string();
  } else {
    o.out = r.out;
  }
  o.source = "dsem (Python)";
  if (r.untilLoad) o.targetLoad = *r.untilLoad;
  if (r.untilFailure) o.targetLoad = 0;
  if (r.steps) o.untilStep = scene_->clock.step + *r.steps;
  o.vtkEvery = r.vtk ? cli::SceneRunOptions::kVtkAutomatic : cli::SceneRunOptions::kVtkOff;
  o.pictures = r.pictures;
  o.quiet = r.quiet;
  o.silent = r.quiet;
  std::optional<py::error_already_set> raised;
  if (!r.callback.is_none()) {
    o.everySteps = r.every;
    o.observer = [&](const Scene&) {
      py::gil_scoped_acquire gil;
      try {
        return py::bool_(r.callback(this)).cast<bool>();
      } catch (py::error_already_set& e) {
        raised.emplace(std::move(e));
        return true;
      }
    };
  }
  int status = 0;
  std::string error;
  state_->running = true;
  state_->thread = std::this_thread::get_id();
  {
    py::gil_scoped_release release;
    const std::lock_guard<std::mutex> one(runMutex);
    // Python's own handlers, put back whole (flags too) after the driver's,
    // which leaves the defaults.
    struct sigaction oldInt {}, oldTerm {};
    sigaction(SIGINT, nullptr, &oldInt);
    sigaction(SIGTERM, nullptr, &oldTerm);
    try {
      status = cli::runScene(*scene_, o);
    } catch (const std::exception& e) {
      error = e.what();
    }
    sigaction(SIGINT, &oldInt, nullptr);
    sigaction(SIGTERM, &oldTerm, nullptr);
  }
  state_->running = false;
  py::dict summary;
  const fs::path summaryFile = fs::path(o.out) / "summary.json";
  if (fs::exists(summaryFile)) {
    py::module_ json = py::module_::import("json");
    py::object file = py::module_::import("builtins").attr("open")(summaryFile.string(), "r", "encoding"_a = "utf-8");
    summary = json.attr("load")(file);
    file.attr("close")();
  }
  if (temporary) {
    std::error_code ignored;
    fs::remove_all(o.out, ignored);
  }
  if (raised) throw std::move(*raised);
  if (!error.empty()) throw std::runtime_error(error);
  if (status == 130) {  // Ctrl-C: the scene stopped between two steps, valid and saveable
    PyErr_SetNone(PyExc_KeyboardInterrupt);
    throw py::error_already_set();
  }
  summary["exit_status"] = status;
  return summary;
}

py::dict PyScene::bonds() const {
  state_->check(false);
  const auto& bonds = scene_->bonds.bonds;
  const auto n = static_cast<py::ssize_t>(bonds.size());
  py::array_t<int> bodies({n, py::ssize_t{2}});
  py::array_t<double> epsN(n), epsT(n), area(n), length(n);
  py::array_t<bool> intact(n);
  py::array_t<long> breakStep(n);
  py::array_t<int> mode(n), mechanism(n);
  auto b = bodies.mutable_unchecked<2>();
  for (py::ssize_t k = 0; k < n; ++k) {
    b(k, 0) = bonds[k].body1;
    b(k, 1) = bonds[k].body2;
    epsN.mutable_at(k) = bonds[k].strainNormal;
    epsT.mutable_at(k) = bonds[k].strainTangential;
    area.mutable_at(k) = bonds[k].area;
    length.mutable_at(k) = bonds[k].length;
    intact.mutable_at(k) = !bonds[k].broken;
    breakStep.mutable_at(k) = -1;
    mode.mutable_at(k) = 0;
    mechanism.mutable_at(k) = 0;
  }
  for (const BondBreak& r : scene_->bonds.breaks)
    if (r.bond >= 0 && r.bond < n && breakStep.at(r.bond) < 0) {
      breakStep.mutable_at(r.bond) = r.step;
      mode.mutable_at(r.bond) = static_cast<int>(r.mode);
      mechanism.mutable_at(r.bond) = static_cast<int>(r.mechanism);
    }
  py::dict d;
  d["bodies"] = bodies;
  d["intact"] = intact;
  d["eps_n"] = epsN;
  d["eps_t"] = epsT;
  d["area_m2"] = area;
  d["length_m"] = length;
  d["break_step"] = breakStep;
  d["mode"] = mode;
  d["mechanism"] = mechanism;
  return d;
}

py::dict PyScene::contacts() const {
  state_->check(false);
  const auto& list = scene_->contacts.contacts;
  const auto n = static_cast<py::ssize_t>(list.size());
  py::array_t<int> bodies({n, py::ssize_t{2}});
  py::array_t<int> pairs(n);
  auto b = bodies.mutable_unchecked<2>();
  for (py::ssize_t k = 0; k < n; ++k) {
    b(k, 0) = list[k].body1;
    b(k, 1) = list[k].body2;
    pairs.mutable_at(k) = list[k].pairCount;
  }
  py::dict d;
  d["bodies"] = bodies;
  d["feature_pairs"] = pairs;
  return d;
}

py::dict PyScene::history() const {
  state_->check(false);
  const HistoryRecorder* recorder = scene_->findEngine<HistoryRecorder>();
  const std::vector<HistoryRow> none;
  const std::vector<HistoryRow>& rows = recorder ? recorder->rows() : none;
  const auto n = static_cast<py::ssize_t>(rows.size());
  py::array_t<long> step(n), mode1(n), mode2(n);
  py::array_t<double> time(n), closure(n), load(n), top(n), bottom(n), cmod(n), kinetic(n), unbalanced(n);
  for (py::ssize_t k = 0; k < n; ++k) {
    const HistoryRow& r = rows[k];
    step.mutable_at(k) = r.step;
    time.mutable_at(k) = r.time_s;
    closure.mutable_at(k) = r.platen_disp_m;
    load.mutable_at(k) = r.load_N;
    top.mutable_at(k) = r.load_top_N;
    bottom.mutable_at(k) = r.load_bottom_N;
    cmod.mutable_at(k) = r.cmod_m;
    mode1.mutable_at(k) = r.broken_mode1;
    mode2.mutable_at(k) = r.broken_mode2;
    kinetic.mutable_at(k) = r.kinetic_J;
    unbalanced.mutable_at(k) = r.unbalanced_force_N;
  }
  py::dict d;
  d["step"] = step;
  d["time_s"] = time;
  d["platen_disp_m"] = closure;
  d["load_N"] = load;
  d["load_top_N"] = top;
  d["load_bottom_N"] = bottom;
  d["cmod_m"] = cmod;
  d["broken_mode1"] = mode1;
  d["broken_mode2"] = mode2;
  d["kinetic_J"] = kinetic;
  d["unbalanced_force_N"] = unbalanced;
  return d;
}

// A command's scene from its flags; bad input is a ValueError with the
// command's own message.
PyScene buildCommandScene(const std::string& command, const std::vector<std::string>& args) {
  try {
    if (command == "ccnbd") return PyScene(cli::platenTestScene(args, false));
    if (command == "brazilian") return PyScene(cli::platenTestScene(args, true));
    if (command == "ucs") return PyScene(cli::ucsTestScene(args));
  } catch (const cli::UsageError& e) {
    throw py::value_error(e.what());
  } catch (const std::invalid_argument& e) {
    throw py::value_error(e.what());
  }
  throw py::value_error("no test command '" + command + "' (ccnbd, brazilian or ucs)");
}

PyScene loadSceneFile(const std::string& path) {
  try {
    return PyScene(loadScene(path));
  } catch (const SceneFileError& e) {
    throw py::value_error(e.what());
  }
}

// A read-only view of one member of every body, checked as every read is.
template <int Width, class Member>
py::array bodyMemberView(py::object self, Member member) {
  auto& s = self.cast<PyScene&>();
  s.state_->check(false);
  const auto& bodies = s.scene_->bodies;
  return bodyView<Width>(s.scene_, bodies.empty() ? nullptr : member(bodies[0]), self);
}

}  // namespace

PYBIND11_MODULE(_dsem, m) {
  m.doc() = "dsem: bonded sphero-polyhedra for rock fracture (the compiled part; import dsem)";
  m.def("build", &buildCommandScene, "command"_a, "args"_a,
        "The scene `dsem COMMAND ARGS -o FILE` would write (ccnbd, brazilian, ucs).");
  m.def("load", &loadSceneFile, "path"_a, "A scene file (.xml, .xml.gz or .bin).");
  m.def("engine_types", &engineTypeNames, "The engine types a scene may hold.");

  py::class_<PyEngine>(m, "Engine")
      .def_property_readonly("type", &PyEngine::type)
      .def_property_readonly("fields", &PyEngine::fieldNames, "Its scene-file field names, in file order.")
      .def("__getitem__", &PyEngine::get)
      .def("__setitem__", &PyEngine::set)
      .def("__repr__", [](const PyEngine& e) { return "<dsem engine " + e.type() + ">"; });

  py::class_<RunRequest>(m, "_RunRequest")
      .def(py::init<>())
      .def_readwrite("until_load", &RunRequest::untilLoad)
      .def_readwrite("until_failure", &RunRequest::untilFailure)
      .def_readwrite("steps", &RunRequest::steps)
      .def_readwrite("callback", &RunRequest::callback)
      .def_readwrite("every", &RunRequest::every)
      .def_readwrite("out", &RunRequest::out)
      .def_readwrite("vtk", &RunRequest::vtk)
      .def_readwrite("pictures", &RunRequest::pictures)
      .def_readwrite("quiet", &RunRequest::quiet);

  py::class_<PyScene>(m, "Scene")
      .def_property_readonly("step", &PyScene::step)
      .def_property_readonly("time", &PyScene::time)
      .def_property_readonly("dt", &PyScene::dt)
      .def_property_readonly("info", &PyScene::info)
      .def("__len__", &PyScene::bodyCount)
      .def("save", &PyScene::save, "path"_a)
      .def_property_readonly("engines", &PyScene::engines)
      .def("insert_engine", &PyScene::insertEngine, "index"_a, "type"_a)
      .def("remove_engine", &PyScene::removeEngine, "index"_a)
      .def("_run", &PyScene::run)
      .def("bonds", &PyScene::bonds)
      .def("contacts", &PyScene::contacts)
      .def("history", &PyScene::history)
      .def_property_readonly("positions",
                             [](py::object self) {
                               return bodyMemberView<3>(self, [](const Body& b) { return b.position.data(); });
                             })
      .def_property_readonly("velocities",
                             [](py::object self) {
                               return bodyMemberView<3>(self, [](const Body& b) { return b.velocity.data(); });
                             })
      .def_property_readonly("angular_velocities",
                             [](py::object self) {
                               return bodyMemberView<3>(self, [](const Body& b) { return b.angularVelocity.data(); });
                             })
      .def_property_readonly("orientations", [](py::object self) {
        return bodyMemberView<4>(self, [](const Body& b) { return b.orientation.coeffs().data(); });
      });
}
