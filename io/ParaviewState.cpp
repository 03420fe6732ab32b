#include "io/ParaviewState.hpp"

#include "io/RunOutput.hpp"
#include "io/VtkRecorder.hpp"

#include <array>
#include <sstream>
#include <vector>

namespace dsem {
namespace {

constexpr const auto& kCollectionParts = VtkRecorder::kPartNames;
constexpr int kReader = 100, kFirstBlock = 110, kDisplacementColours = 200, kStateColours = 201,
              kFirstRepresentation = 300, kView = 400, kTimeKeeper = 500, kAnimation = 501, kLayout = 600;

std::string escaped(const std::string& text) {
  std::string out;
  for (char c : text) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      default: out += c;
    }
  }
  return out;
}

class StateWriter {
 public:
  void property(int id, const std::string& name, const std::vector<std::string>& values) {
    o_ << "      <Property name=\"" << name << "\" id=\"" << id << '.' << name << "\" number_of_elements=\""
       << values.size() << "\">\n";
    for (std::size_t k = 0; k < values.size(); ++k)
      o_ << "        <Element index=\"" << k << "\" value=\"" << escaped(values[k]) << "\"/>\n";
    o_ << "      </Property>\n";
  }
  void numbers(int id, const std::string& name, const std::vector<double>& values) {
    std::vector<std::string> text;
    for (double v : values) text.push_back(roundTripText(v));
    property(id, name, text);
  }
  void proxies(int id, const std::string& name, const std::vector<int>& ids, bool outputPort = false) {
    o_ << "      <Property name=\"" << name << "\" id=\"" << id << '.' << name << "\" number_of_elements=\""
       << ids.size() << "\">\n";
    for (int p : ids) o_ << "        <Proxy value=\"" << p << '"' << (outputPort ? " output_port=\"0\"" : "") << "/>\n";
    o_ << "      </Property>\n";
  }
  void open(const char* group, const char* type, int id, int servers = 21) {
    o_ << "    <Proxy group=\"" << group << "\" type=\"" << type << "\" id=\"" << id << "\" servers=\"" << servers
       << "\">\n";
  }
  void close() { o_ << "    </Proxy>\n"; }
  void collection(const char* name, const std::vector<std::pair<int, std::string>>& items) {
    o_ << "    <ProxyCollection name=\"" << name << "\">\n";
    for (const auto& [id, item] : items) o_ << "      <Item id=\"" << id << "\" name=\"" << escaped(item) << "\"/>\n";
    o_ << "    </ProxyCollection>\n";
  }
  std::ostringstream& raw() { return o_; }

 private:
  std::ostringstream o_;
};

void writePipeline(StateWriter& w, const ParaviewView& v) {
  w.open("sources", "PVDReader", kReader);
  w.property(kReader, "FileName", {v.collectionFile});
  w.close();
  for (int k = 0; k < static_cast<int>(kCollectionParts.size()); ++k) {
    w.open("filters", "ExtractBlock", kFirstBlock + k);
    w.proxies(kFirstBlock + k, "Input", {kReader}, true);
    w.property(kFirstBlock + k, "Selectors", {std::string("/Root/") + kCollectionParts[k]});
    w.close();
  }
}

void writeColourMaps(StateWriter& w, const ParaviewView& v) {
  // Cool to warm over [0, the largest displacement at the frame shown].
  const double top = v.largestDisplacement > 0 ? v.largestDisplacement : 1e-9;
  w.open("lookup_tables", "PVLookupTable", kDisplacementColours);
  w.property(kDisplacementColours, "ColorSpace", {"Diverging"});
  w.property(kDisplacementColours, "VectorMode", {"Magnitude"});
  w.property(kDisplacementColours, "AutomaticRescaleRangeMode", {"Never"});
  w.numbers(kDisplacementColours, "RGBPoints", {0, 0.231, 0.298, 0.753, top, 0.706, 0.016, 0.149});
  w.close();
  // The bonds' state (VtkRecorder's "state" array): one colour per value.
  w.open("lookup_tables", "PVLookupTable", kStateColours);
  w.property(kStateColours, "IndexedLookup", {"1"});
  w.property(kStateColours, "Annotations",
             {"0", "intact", "1", "broken: tension", "2", "broken: shear", "3", "broken: mixed"});
  w.numbers(kStateColours, "IndexedColors", {0.8, 0.8, 0.8, 0.1, 0.35, 0.95, 0.9, 0.1, 0.1, 1.0, 0.6, 0.0});
  w.property(kStateColours, "AutomaticRescaleRangeMode", {"Never"});
  w.close();
}

void writeRepresentations(StateWriter& w) {
  for (int k = 0; k < static_cast<int>(kCollectionParts.size()); ++k) {
    const int id = kFirstRepresentation + k;
    const std::string part = kCollectionParts[k];
    w.open("representations", "UnstructuredGridRepresentation", id);
    w.proxies(id, "Input", {kFirstBlock + k}, true);
    w.property(id, "Visibility", {"1"});
    w.property(id, "Representation", {"Surface"});
    if (part == "particles") {
      // See-through, so that the bonds inside the disc show.
      w.property(id, "ColorArrayName", {"", "", "", "1", "displacement"});
      w.proxies(id, "LookupTable", {kDisplacementColours});
      w.property(id, "Opacity", {"0.35"});
    } else if (part == "bonds" || part == "cracks") {
      w.property(id, "ColorArrayName", {"", "", "", "1", "state"});
      w.proxies(id, "LookupTable", {kStateColours});
      w.property(id, "LineWidth", {"2"});
    }
    w.close();
  }
}

void writeViewAndTime(StateWriter& w, const ParaviewView& v) {
  std::vector<int> representations;
  for (int k = 0; k < static_cast<int>(kCollectionParts.size()); ++k) representations.push_back(kFirstRepresentation + k);
  const double distance = 20 * v.halfHeight;
  w.open("views", "RenderView", kView);
  w.proxies(kView, "Representations", representations);
  w.numbers(kView, "ViewTime", {v.time});
  w.numbers(kView, "CameraPosition", {v.centre[0], v.centre[1], v.centre[2] + distance});
  w.numbers(kView, "CameraFocalPoint", {v.centre[0], v.centre[1], v.centre[2]});
  w.numbers(kView, "CameraViewUp", {0, 1, 0});
  w.property(kView, "CameraParallelProjection", {"1"});
  w.numbers(kView, "CameraParallelScale", {v.halfHeight});
  w.property(kView, "UseColorPaletteForBackground", {"0"});
  w.numbers(kView, "Background", {1, 1, 1});
  w.close();
  w.open("misc", "TimeKeeper", kTimeKeeper, 16);
  w.numbers(kTimeKeeper, "Time", {v.time});
  w.proxies(kTimeKeeper, "Views", {kView});
  w.proxies(kTimeKeeper, "TimeSources", {kReader});
  w.close();
  w.open("animation", "AnimationScene", kAnimation, 16);
  w.numbers(kAnimation, "AnimationTime", {v.time});
  w.proxies(kAnimation, "TimeKeeper", {kTimeKeeper});
  w.proxies(kAnimation, "ViewModules", {kView});
  w.property(kAnimation, "PlayMode", {"2"});  // snap to the frames' times
  w.close();
  w.open("misc", "ViewLayout", kLayout, 20);
  w.raw() << "      <Layout number_of_elements=\"1\">\n        <Item direction=\"0\" fraction=\"0.5\" view=\"" << kView
          << "\"/>\n      </Layout>\n";
  w.close();
}

void writeCollections(StateWriter& w) {
  std::vector<std::pair<int, std::string>> sources{{kReader, "scene.pvd"}}, representations;
  for (int k = 0; k < static_cast<int>(kCollectionParts.size()); ++k) {
    sources.emplace_back(kFirstBlock + k, kCollectionParts[k]);
    representations.emplace_back(kFirstRepresentation + k, std::string(kCollectionParts[k]) + " representation");
  }
  w.collection("sources", sources);
  w.collection("lookup_tables", {{kDisplacementColours, "displacement.PVLookupTable"},
                                 {kStateColours, "state.PVLookupTable"}});
  w.collection("representations", representations);
  w.collection("views", {{kView, "RenderView1"}});
  w.collection("timekeeper", {{kTimeKeeper, "TimeKeeper1"}});
  w.collection("animation", {{kAnimation, "AnimationScene1"}});
  w.collection("layouts", {{kLayout, "Layout #1"}});
}

}  // namespace

std::string paraviewStateText(const ParaviewView& view) {
  StateWriter w;
  w.raw() << "<?xml version=\"1.0\"?>\n<GenericParaViewApplication>\n  <ServerManagerState version=\"5.11.0\">\n";
  writePipeline(w, view);
  writeColourMaps(w, view);
  writeRepresentations(w);
  writeViewAndTime(w, view);
  writeCollections(w);
  w.raw() << "  </ServerManagerState>\n</GenericParaViewApplication>\n";
  return w.raw().str();
}

}  // namespace dsem
