// Run output files: exact headers, bit-exact numbers, no NaN/inf ever written,
// and a failed write never damages a good file from an earlier run.
#include "TestSupport.hpp"

#include <gtest/gtest.h>

#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "io/RunOutput.hpp"

namespace fs = std::filesystem;

namespace {

using dsem::testing::slurp;
using dsem::testing::TempDir;

std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string l; std::getline(in, l);) out.push_back(l);
  return out;
}

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> out;
  std::istringstream in(line);
  for (std::string f; std::getline(in, f, ',');) out.push_back(f);
  return out;
}

double parse(const std::string& s) {
  char* end = nullptr;
  const double v = std::strtod(s.c_str(), &end);
  EXPECT_EQ(*end, '\0') << s;
  return v;
}

// Awkward values: not representable in few digits, tiny, huge, negative zero.
dsem::HistoryRow sampleRow() {
  dsem::HistoryRow r;
  r.step = 123456789L;
  r.time_s = 0.1 + 0.2;
  r.platen_disp_m = -1.0 / 3.0;
  r.load_N = 6.02214076e23;
  r.load_top_N = 4.9e-324;
  r.load_bottom_N = -0.0;
  r.cmod_m = std::nextafter(1.0, 2.0);
  r.broken_mode1 = 7;
  r.broken_mode2 = 42;
  r.kinetic_J = 1e-300;
  r.unbalanced_force_N = 2.5e-7;
  return r;
}

dsem::BondBreak sampleBreak(dsem::BreakMode mode) {
  dsem::BondBreak b;
  b.step = 17;
  b.time = 1.0 / 7.0;
  b.bond = 3;
  b.position = dsem::Vec3(0.1, -2.5e-3, 1.0 / 3.0);
  b.strainNormal = 1.2345678901234567e-4;
  b.strainTangential = 0.0;
  b.mode = mode;
  return b;
}

const double kBad[] = {std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity(),
                       -std::numeric_limits<double>::infinity()};

}  // namespace

TEST(RunOutput, HistoryHeaderAndRowRoundTrip) {
  TempDir dir;
  const dsem::HistoryRow r = sampleRow();
  {
    dsem::HistoryWriter w(dir.path.string(), 1);
    EXPECT_EQ(w.path(), dir.file("history.csv"));
    w.append(r);
    EXPECT_FALSE(fs::exists(dir.file("history.csv")));  // only the .tmp during a run
    EXPECT_TRUE(fs::exists(dir.file("history.csv.tmp")));
    w.close();
    EXPECT_EQ(w.rows(), 1);
  }
  EXPECT_FALSE(fs::exists(dir.file("history.csv.tmp")));
  const auto ls = lines(slurp(dir.file("history.csv")));
  ASSERT_EQ(ls.size(), 2u);
  EXPECT_EQ(ls[0],
            "step,time_s,platen_disp_m,load_N,load_top_N,load_bottom_N,cmod_m,broken_mode1,"
            "broken_mode2,kinetic_J,unbalanced_force_N");
  const auto f = split(ls[1]);
  ASSERT_EQ(f.size(), 11u);
  EXPECT_EQ(std::stol(f[0]), r.step);
  EXPECT_EQ(parse(f[1]), r.time_s);
  EXPECT_EQ(parse(f[2]), r.platen_disp_m);
  EXPECT_EQ(parse(f[3]), r.load_N);
  EXPECT_EQ(parse(f[4]), r.load_top_N);
  EXPECT_EQ(parse(f[5]), r.load_bottom_N);
  EXPECT_TRUE(std::signbit(parse(f[5])));
  EXPECT_EQ(parse(f[6]), r.cmod_m);
  EXPECT_EQ(std::stol(f[7]), r.broken_mode1);
  EXPECT_EQ(std::stol(f[8]), r.broken_mode2);
  EXPECT_EQ(parse(f[9]), r.kinetic_J);
  EXPECT_EQ(parse(f[10]), r.unbalanced_force_N);
}

TEST(RunOutput, HistoryRefusesNonFiniteInEveryColumn) {
  double dsem::HistoryRow::*columns[] = {&dsem::HistoryRow::time_s,        &dsem::HistoryRow::platen_disp_m,
                                         &dsem::HistoryRow::load_N,        &dsem::HistoryRow::load_top_N,
                                         &dsem::HistoryRow::load_bottom_N, &dsem::HistoryRow::cmod_m,
                                         &dsem::HistoryRow::kinetic_J,     &dsem::HistoryRow::unbalanced_force_N};
  const char* names[] = {"time_s",        "platen_disp_m", "load_N",    "load_top_N",
                         "load_bottom_N", "cmod_m",        "kinetic_J", "unbalanced_force_N"};
  TempDir dir;
  dsem::HistoryWriter w(dir.path.string(), 1);
  w.append(sampleRow());
  for (std::size_t c = 0; c < std::size(columns); ++c) {
    for (const double bad : kBad) {
      dsem::HistoryRow r = sampleRow();
      r.step = 900 + static_cast<long>(c);
      r.*columns[c] = bad;
      try {
        w.append(r);
        ADD_FAILURE() << names[c] << " = " << bad << " was accepted";
      } catch (const std::runtime_error& e) {
        const std::string msg = e.what();
        EXPECT_NE(msg.find(std::string("'") + names[c] + "'"), std::string::npos) << msg;
        EXPECT_NE(msg.find("step " + std::to_string(r.step)), std::string::npos) << msg;
      }
    }
  }
  w.append(sampleRow());  // still usable after a refusal
  w.close();
  const std::string text = slurp(dir.file("history.csv"));
  EXPECT_EQ(lines(text).size(), 3u);  // header + two good rows, no partial lines
  EXPECT_EQ(text.find("nan"), std::string::npos);
  EXPECT_EQ(text.find("inf"), std::string::npos);
}

TEST(RunOutput, FailedRunLeavesOldHistoryIntactAndTmpForInspection) {
  TempDir dir;
  {
    dsem::HistoryWriter w(dir.path.string());
    w.append(sampleRow());
    w.close();
  }
  const std::string good = slurp(dir.file("history.csv"));
  try {
    dsem::HistoryWriter w(dir.path.string(), 1);
    w.append(sampleRow());
    dsem::HistoryRow r = sampleRow();
    r.load_N = std::numeric_limits<double>::quiet_NaN();
    w.append(r);  // throws: the run fails and the writer unwinds without close()
    FAIL() << "NaN accepted";
  } catch (const std::runtime_error&) {
  }
  EXPECT_EQ(slurp(dir.file("history.csv")), good);
  ASSERT_TRUE(fs::exists(dir.file("history.csv.tmp")));
  EXPECT_EQ(lines(slurp(dir.file("history.csv.tmp"))).size(), 2u);  // what the run got to
}

TEST(RunOutput, HistoryFlushesEveryNRows) {
  TempDir dir;
  dsem::HistoryWriter w(dir.path.string(), 3);
  for (int i = 0; i < 3; ++i) w.append(sampleRow());
  // Three rows reached the .tmp on disk before close(): a crash now loses none.
  EXPECT_EQ(lines(slurp(w.tmpPath())).size(), 4u);
  w.close();
}

TEST(RunOutput, CracksHeaderModesAndRoundTrip) {
  TempDir dir;
  const auto b1 = sampleBreak(dsem::BreakMode::ModeI);
  const auto b2 = sampleBreak(dsem::BreakMode::ModeII);
  dsem::writeCracksCsv(dir.file("cracks.csv"), {b1, b2});
  EXPECT_FALSE(fs::exists(dir.file("cracks.csv.tmp")));
  const auto ls = lines(slurp(dir.file("cracks.csv")));
  ASSERT_EQ(ls.size(), 3u);
  EXPECT_EQ(ls[0], "step,time_s,x_m,y_m,z_m,eps_n,eps_t,mode");
  const auto f = split(ls[1]);
  ASSERT_EQ(f.size(), 8u);
  EXPECT_EQ(std::stol(f[0]), b1.step);
  EXPECT_EQ(parse(f[1]), b1.time);
  EXPECT_EQ(parse(f[2]), b1.position.x());
  EXPECT_EQ(parse(f[3]), b1.position.y());
  EXPECT_EQ(parse(f[4]), b1.position.z());
  EXPECT_EQ(parse(f[5]), b1.strainNormal);
  EXPECT_EQ(parse(f[6]), b1.strainTangential);
  EXPECT_EQ(f[7], "I");
  EXPECT_EQ(split(ls[2])[7], "II");
}

TEST(RunOutput, CracksRefuseNonFiniteAndKeepOldFile) {
  TempDir dir;
  const std::string path = dir.file("cracks.csv");
  dsem::writeCracksCsv(path, {sampleBreak(dsem::BreakMode::ModeI)});
  const std::string good = slurp(path);
  for (const double bad : kBad) {
    for (int column = 0; column < 6; ++column) {
      auto b = sampleBreak(dsem::BreakMode::ModeII);
      if (column == 0) b.time = bad;
      if (column >= 1 && column <= 3) b.position[column - 1] = bad;
      if (column == 4) b.strainNormal = bad;
      if (column == 5) b.strainTangential = bad;
      const char* names[] = {"time_s", "x_m", "y_m", "z_m", "eps_n", "eps_t"};
      try {
        dsem::writeCracksCsv(path, {sampleBreak(dsem::BreakMode::ModeI), b});
        ADD_FAILURE() << names[column] << " accepted";
      } catch (const std::runtime_error& e) {
        EXPECT_NE(std::string(e.what()).find(names[column]), std::string::npos) << e.what();
      }
      EXPECT_EQ(slurp(path), good);
    }
  }
}

TEST(RunOutput, SummaryJsonValuesAndEscaping) {
  TempDir dir;
  const std::string path = dir.file("summary.json");
  dsem::writeSummaryJson(path, {{"peak_load_N", 0.1 + 0.2},
                                {"steps", 12345},  // int literal -> long
                                {"ok", true},
                                {"name", "plain"},  // literal -> std::string, not bool
                                {"weird", std::string("q\"b\\n\nt\tc\x01z\x1f")},
                                {"missing", nullptr}});
  const std::string text = slurp(path);
  EXPECT_EQ(text,
            "{\n"
            "  \"peak_load_N\": 0.30000000000000004,\n"
            "  \"steps\": 12345,\n"
            "  \"ok\": true,\n"
            "  \"name\": \"plain\",\n"
            "  \"weird\": \"q\\\"b\\\\n\\nt\\tc\\u0001z\\u001f\",\n"
            "  \"missing\": null\n"
            "}\n");
  EXPECT_EQ(dsem::jsonEscape("\b\f\r"), "\\b\\f\\r");
  EXPECT_EQ(dsem::jsonEscape("caf\xc3\xa9"), "caf\xc3\xa9");  // UTF-8 passes through
  dsem::writeSummaryJson(dir.file("empty.json"), {});
  EXPECT_EQ(slurp(dir.file("empty.json")), "{}\n");
}

TEST(RunOutput, SummaryJsonRefusesNonFiniteAndKeepsOldFile) {
  TempDir dir;
  const std::string path = dir.file("summary.json");
  dsem::writeSummaryJson(path, {{"a", 1.0}});
  const std::string good = slurp(path);
  for (const double bad : kBad) {
    try {
      dsem::writeSummaryJson(path, {{"a", 2.0}, {"cmod_at_peak_m", bad}});
      ADD_FAILURE() << bad << " accepted";
    } catch (const std::runtime_error& e) {
      EXPECT_NE(std::string(e.what()).find("'cmod_at_peak_m'"), std::string::npos) << e.what();
    }
    EXPECT_EQ(slurp(path), good);
  }
  EXPECT_THROW(dsem::writeSummaryJson(path, {{"a", 1L}, {"a", 2L}}), std::runtime_error);
  EXPECT_EQ(slurp(path), good);
}

TEST(RunOutput, UnwritableDirectoryThrowsWithPath) {
  // Tests may run as root, where permission bits do not stop writes; a missing
  // directory and a "directory" that is a regular file fail for everyone.
  TempDir dir;
  const std::string missing = dir.file("no_such_dir");
  std::ofstream(dir.file("plain_file")) << "x";
  const std::string notDir = dir.file("plain_file");
  const std::pair<std::string, std::string> cases[] = {{missing, std::strerror(ENOENT)},
                                                       {notDir, std::strerror(ENOTDIR)}};
  for (const auto& [dir_, reason_] : cases) {
    const std::string& d = dir_;  // named: clang 14 lambdas cannot capture structured bindings
    const std::string& reason = reason_;
    auto expectPath = [&](auto&& write) {
      try {
        write();
        ADD_FAILURE() << "no error writing under " << d;
      } catch (const std::runtime_error& e) {
        const std::string msg = e.what();
        EXPECT_NE(msg.find(d), std::string::npos) << msg;
        EXPECT_NE(msg.find(reason), std::string::npos) << msg;
      }
    };
    expectPath([&] { dsem::HistoryWriter w(d); });
    expectPath([&] { dsem::writeCracksCsv(d + "/cracks.csv", {}); });
    expectPath([&] { dsem::writeSummaryJson(d + "/summary.json", {{"a", true}}); });
  }
}
