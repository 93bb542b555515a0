// The restart file keeps named arrays of each element type (and of records, such as a
// triangle's indices) and a JSON meta to the bit; a
// missing or mistyped array is named in its error; a writer that never commits leaves the
// previous file whole; a restart of another run is refused with the key that differs.
#include "core/output/restart_file.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include "../reference/temp_dir.hpp"

namespace tf {
namespace {

using testing::TempDir;

enum class Colour : std::uint8_t { red, green, blue };

template <class F>
std::string error_of(F&& f) {
  try {
    f();
  } catch (const std::exception& e) {
    return e.what();
  }
  return "";
}

TEST(RestartFile, KeepsEveryElementTypeAndTheMeta) {
  TempDir tmp;
  const auto file = tmp.path() / "restart.h5";
  const std::vector<double> x{0.1, -2.5e-300, std::numeric_limits<double>::quiet_NaN(), 1.0 / 3.0};
  const std::vector<std::uint32_t> order{4000000000u, 0, 7};
  const std::vector<std::int64_t> steps{-1, 1LL << 40};
  const std::vector<Colour> colours{Colour::blue, Colour::red};
  const std::vector<std::int32_t> none;
  const std::vector<std::array<std::int32_t, 3>> triangles{{0, 1, 2}, {2, 1, 3}};
  const std::vector<std::uint64_t> bytes{1ULL << 63};
  {
    RestartWriter out(file);
    out.put("x", x);
    out.put("order", order);
    out.put("steps", steps);
    out.put("colours", colours);
    out.put("none", none);
    out.put("triangles", triangles);
    out.put("bytes", bytes);
    EXPECT_FALSE(std::filesystem::exists(file));  // only the .tmp until commit
    out.commit({{"time_s", 12.5}, {"solver", "sph"}});
  }
  EXPECT_TRUE(std::filesystem::exists(file));
  EXPECT_FALSE(std::filesystem::exists(tmp.path() / "restart.h5.tmp"));

  const RestartReader in(file);
  EXPECT_EQ(in.meta()["time_s"], 12.5);
  EXPECT_EQ(in.meta()["solver"], "sph");
  std::vector<double> x2;
  in.get("x", x2);
  ASSERT_EQ(x2.size(), x.size());
  for (std::size_t i = 0; i < x.size(); ++i)
    if (std::isnan(x[i])) EXPECT_TRUE(std::isnan(x2[i]));
    else EXPECT_EQ(x2[i], x[i]);
  std::vector<std::uint32_t> order2;
  in.get("order", order2);
  EXPECT_EQ(order2, order);
  std::vector<std::int64_t> steps2;
  in.get("steps", steps2);
  EXPECT_EQ(steps2, steps);
  std::vector<Colour> colours2;
  in.get("colours", colours2);
  EXPECT_EQ(colours2, colours);
  std::vector<std::int32_t> none2{1, 2};
  in.get("none", none2);
  EXPECT_TRUE(none2.empty());
  std::vector<std::array<std::int32_t, 3>> triangles2;
  in.get("triangles", triangles2);
  EXPECT_EQ(triangles2, triangles);
  std::vector<std::int32_t> flat;
  in.get("triangles", flat);  // a record array is its components
  EXPECT_EQ(flat, (std::vector<std::int32_t>{0, 1, 2, 2, 1, 3}));
  std::vector<std::array<std::int32_t, 4>> fours;
  EXPECT_THROW(in.get("triangles", fours), std::runtime_error);  // 6 values are not records of 4
  std::vector<std::uint64_t> bytes2;
  in.get("bytes", bytes2);
  EXPECT_EQ(bytes2, bytes);
}

TEST(RestartFile, MissingOrMistypedArraysAreNamed) {
  TempDir tmp;
  const auto file = tmp.path() / "restart.h5";
  {
    RestartWriter out(file);
    out.put("x", std::vector<double>{1.0});
    EXPECT_NE(error_of([&] { out.put("x", std::vector<double>{2.0}); }).find("'x' written twice"), std::string::npos);
    out.commit({});
  }
  const RestartReader in(file);
  std::vector<double> d;
  std::vector<std::uint32_t> u;
  const std::string missing = error_of([&] { in.get("y", d); });
  EXPECT_NE(missing.find(file.string()), std::string::npos) << missing;
  EXPECT_NE(missing.find("'y' is missing"), std::string::npos) << missing;
  EXPECT_NE(error_of([&] { in.get("x", u); }).find("another element type"), std::string::npos);
  double scalar = 0;
  RestartLoad{in}("x", scalar);
  EXPECT_EQ(scalar, 1.0);
}

TEST(RestartFile, AnUncommittedWriterLeavesThePreviousFile) {
  TempDir tmp;
  const auto file = tmp.path() / "restart.h5";
  {
    RestartWriter out(file);
    out.put("x", std::vector<double>{1.0});
    out.commit({{"time_s", 1.0}});
  }
  {
    RestartWriter out(file);  // a run killed while writing its next restart
    out.put("x", std::vector<double>{2.0});
  }
  EXPECT_FALSE(std::filesystem::exists(tmp.path() / "restart.h5.tmp"));
  EXPECT_EQ(RestartReader(file).meta()["time_s"], 1.0);
}

TEST(RestartFile, NoFileOrNotARestartFileIsSaid) {
  TempDir tmp;
  EXPECT_NE(error_of([&] { RestartReader(tmp.path() / "restart.h5"); }).find("no restart file"), std::string::npos);
  const auto text = tmp.write("restart.h5", "not HDF5");
  EXPECT_NE(error_of([&] { RestartReader r(text); }).find(text.string()), std::string::npos);
}

TEST(RestartFile, ARestartOfAnotherRunIsRefusedByKey) {
  const nlohmann::json meta = {{"solver", "sph"}, {"scene_sha256", "ab"}, {"dx", 0.05},
                               {"commit", "c1"}, {"numerics", {{"alpha", 0.01}}}, {"time_s", 3.0}};
  nlohmann::json same = meta;
  same.erase("time_s");
  EXPECT_NO_THROW(check_restart_matches("r.h5", meta, same, "the rule"));
  nlohmann::json other = same;
  other["numerics"]["alpha"] = 0.02;
  const std::string why = error_of([&] { check_restart_matches("r.h5", meta, other, "the rule"); });
  EXPECT_NE(why.find("r.h5"), std::string::npos) << why;
  EXPECT_NE(why.find("numerics"), std::string::npos) << why;
  EXPECT_NE(why.find("0.02"), std::string::npos) << why;
  EXPECT_NE(why.find("(the rule)"), std::string::npos) << why;
}

}  // namespace
}  // namespace tf
