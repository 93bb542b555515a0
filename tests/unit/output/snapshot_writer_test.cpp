#include "core/output/snapshot_writer.hpp"

#include <gtest/gtest.h>

#include <regex>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include <hdf5.h>

#include "../reference/temp_dir.hpp"
#include "read_text.hpp"

namespace tf {
namespace {

using testing::read_text;
using testing::TempDir;

// Reading back with the HDF5 C API: one open file, datasets by full path.
class H5Reader {
public:
  explicit H5Reader(const std::filesystem::path& file)
      : file_(H5Fopen(file.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT)) {}
  ~H5Reader() {
    if (file_ >= 0) H5Fclose(file_);
  }
  bool ok() const { return file_ >= 0; }

  bool exists(const std::string& path) const {
    // H5Lexists checks one link at a time: walk the path from the root.
    std::string prefix;
    std::size_t start = 1;
    while (start <= path.size()) {
      const std::size_t end = std::min(path.find('/', start), path.size());
      prefix += "/" + path.substr(start, end - start);
      if (H5Lexists(file_, prefix.c_str(), H5P_DEFAULT) <= 0) return false;
      start = end + 1;
    }
    return !prefix.empty();
  }

  std::vector<hsize_t> dims(const std::string& path) const {
    const hid_t set = H5Dopen2(file_, path.c_str(), H5P_DEFAULT);
    const hid_t space = H5Dget_space(set);
    std::vector<hsize_t> d(static_cast<std::size_t>(H5Sget_simple_extent_ndims(space)));
    H5Sget_simple_extent_dims(space, d.data(), nullptr);
    H5Sclose(space);
    H5Dclose(set);
    return d;
  }

  template <class T>
  std::vector<T> read(const std::string& path, hid_t memory_type) const {
    std::size_t n = 1;
    for (hsize_t d : dims(path)) n *= static_cast<std::size_t>(d);
    std::vector<T> values(n);
    const hid_t set = H5Dopen2(file_, path.c_str(), H5P_DEFAULT);
    if (n > 0) EXPECT_GE(H5Dread(set, memory_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data()), 0);
    H5Dclose(set);
    return values;
  }

  // The stored type: its class (H5T_FLOAT, H5T_INTEGER) and size in bytes.
  std::pair<H5T_class_t, std::size_t> type_of(const std::string& path) const {
    const hid_t set = H5Dopen2(file_, path.c_str(), H5P_DEFAULT);
    const hid_t type = H5Dget_type(set);
    const std::pair<H5T_class_t, std::size_t> t{H5Tget_class(type), H5Tget_size(type)};
    H5Tclose(type);
    H5Dclose(set);
    return t;
  }

  double time_of(const std::string& group) const {
    double t = -1;
    const hid_t a = H5Aopen_by_name(file_, group.c_str(), "time", H5P_DEFAULT, H5P_DEFAULT);
    EXPECT_GE(a, 0) << group;
    H5Aread(a, H5T_NATIVE_DOUBLE, &t);
    H5Aclose(a);
    return t;
  }

  hsize_t group_count() const {
    H5G_info_t info{};
    H5Gget_info(file_, &info);
    return info.nlinks;
  }

private:
  hid_t file_;
};

std::size_t count_of(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (auto at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

std::vector<double> doubles(const H5Reader& h5, const std::string& path) {
  return h5.read<double>(path, H5T_NATIVE_DOUBLE);
}

TEST(SnapshotWriter, PointAndTriangleSnapshotsReadBack) {
  TempDir tmp;
  const auto h5_path = tmp.path() / "snapshots.h5";
  const auto xdmf_path = tmp.path() / "snapshots.xdmf";
  const std::vector<double> x1{0.0, 0.1, 0.2}, y1{0.5, 0.5, 0.6}, p1{10.0, 20.0, 30.0};
  const std::vector<double> v1{1.0, 0.0, 0.5, -0.5, 0.0, 2.0};  // 3 points x 2
  const std::vector<double> x2{0.05, 0.15}, y2{0.4, 0.45}, p2{1.5, 2.5};
  // A unit square of two triangles.
  const std::vector<double> xm{0, 1, 1, 0}, ym{0, 0, 1, 1}, pm{0, 1, 2, 3};
  const std::vector<std::int32_t> tri{0, 1, 2, 0, 2, 3};
  {
    SnapshotWriter w(h5_path, xdmf_path);
    EXPECT_FALSE(std::filesystem::exists(xdmf_path));  // no index before the first snapshot
    w.write_points(0.25, x1, y1, {{"pressure", p1, 1}, {"velocity", v1, 2}});
    EXPECT_EQ(count_of(read_text(xdmf_path), "<Grid "), 2u);  // index rewritten per snapshot
    w.write_points(0.5, x2, y2, {{"pressure", p2, 1}});
    w.write_triangles(0.75, xm, ym, tri, {{"pressure", pm, 1}});
    EXPECT_EQ(w.count(), 3);
    w.close();
  }
  H5Reader h5(h5_path);
  ASSERT_TRUE(h5.ok());
  EXPECT_EQ(h5.group_count(), 3u);
  EXPECT_DOUBLE_EQ(h5.time_of("/snapshot_000000"), 0.25);
  EXPECT_DOUBLE_EQ(h5.time_of("/snapshot_000001"), 0.5);
  EXPECT_DOUBLE_EQ(h5.time_of("/snapshot_000002"), 0.75);

  EXPECT_EQ(doubles(h5, "/snapshot_000000/x"), x1);
  EXPECT_EQ(doubles(h5, "/snapshot_000000/y"), y1);
  EXPECT_EQ(doubles(h5, "/snapshot_000000/z"), std::vector<double>(3, 0.0));
  EXPECT_EQ(doubles(h5, "/snapshot_000000/pressure"), p1);
  EXPECT_EQ(h5.dims("/snapshot_000000/pressure"), (std::vector<hsize_t>{3}));
  EXPECT_EQ(doubles(h5, "/snapshot_000000/velocity"), v1);
  EXPECT_EQ(h5.dims("/snapshot_000000/velocity"), (std::vector<hsize_t>{3, 2}));
  EXPECT_FALSE(h5.exists("/snapshot_000000/triangles"));
  EXPECT_EQ(doubles(h5, "/snapshot_000001/x"), x2);
  EXPECT_EQ(doubles(h5, "/snapshot_000001/pressure"), p2);
  EXPECT_FALSE(h5.exists("/snapshot_000001/velocity"));

  EXPECT_EQ(doubles(h5, "/snapshot_000002/x"), xm);
  EXPECT_EQ(doubles(h5, "/snapshot_000002/y"), ym);
  EXPECT_EQ(h5.dims("/snapshot_000002/triangles"), (std::vector<hsize_t>{2, 3}));
  EXPECT_EQ(h5.read<std::int32_t>("/snapshot_000002/triangles", H5T_NATIVE_INT32), tri);
  EXPECT_EQ(h5.type_of("/snapshot_000002/triangles"), std::make_pair(H5T_INTEGER, std::size_t{4}));
  EXPECT_EQ(h5.type_of("/snapshot_000002/x"), std::make_pair(H5T_FLOAT, std::size_t{8}));

  // The XDMF index: one temporal collection of three grids, each reference found in the file
  // with the shape the index declares.
  const std::string xdmf = read_text(xdmf_path);
  EXPECT_EQ(xdmf.rfind("<?xml", 0), 0u);
  EXPECT_NE(xdmf.find("<Xdmf Version=\"3.0\">"), std::string::npos);
  EXPECT_NE(xdmf.find("CollectionType=\"Temporal\""), std::string::npos);
  EXPECT_EQ(count_of(xdmf, "<Grid "), 4u);
  EXPECT_EQ(count_of(xdmf, "</Grid>"), 4u);
  EXPECT_EQ(count_of(xdmf, "TopologyType=\"Polyvertex\""), 2u);
  EXPECT_EQ(count_of(xdmf, "TopologyType=\"Triangle\" NumberOfElements=\"2\""), 1u);
  EXPECT_EQ(count_of(xdmf, "GeometryType=\"X_Y_Z\""), 3u);
  EXPECT_EQ(count_of(xdmf, "AttributeType=\"Vector\""), 1u);
  EXPECT_EQ(count_of(xdmf, "<Time Value=\"0.75\"/>"), 1u);
  const std::regex item(R"re(<DataItem Dimensions="([0-9 ]+)"[^>]*>snapshots\.h5:([^<]+)</DataItem>)re");
  std::size_t items = 0;
  for (auto it = std::sregex_iterator(xdmf.begin(), xdmf.end(), item); it != std::sregex_iterator(); ++it) {
    const std::string path = (*it)[2];
    ASSERT_TRUE(h5.exists(path)) << path;
    std::string shape;
    for (hsize_t d : h5.dims(path)) shape += (shape.empty() ? "" : " ") + std::to_string(d);
    EXPECT_EQ(shape, (*it)[1].str()) << path;
    ++items;
  }
  // x, y, z for each grid + pressure x 3 + velocity + triangles.
  EXPECT_EQ(items, 3u * 3u + 3u + 1u + 1u);
  EXPECT_EQ(count_of(xdmf, "<DataItem"), items);
}

TEST(SnapshotWriter, BadInputThrowsAndWritesNothing) {
  TempDir tmp;
  SnapshotWriter w(tmp.path() / "s.h5", tmp.path() / "s.xdmf");
  const std::vector<double> x{0, 1, 1}, y{0, 0, 1}, short_y{0, 0}, p{1, 2, 3}, p_short{1, 2};
  EXPECT_THROW(w.write_points(0, x, short_y, {}), std::invalid_argument);
  EXPECT_THROW(w.write_points(0, x, y, {{"p", p_short, 1}}), std::invalid_argument);
  EXPECT_THROW(w.write_points(0, x, y, {{"p", p, 2}}), std::invalid_argument);
  EXPECT_THROW(w.write_points(0, x, y, {{"p", p, 3}}), std::invalid_argument);
  EXPECT_THROW(w.write_points(0, x, y, {{"x", p, 1}}), std::invalid_argument);
  EXPECT_THROW(w.write_points(0, x, y, {{"a/b", p, 1}}), std::invalid_argument);
  EXPECT_THROW(w.write_points(0, x, y, {{"p", p, 1}, {"p", p, 1}}), std::invalid_argument);
  const std::vector<std::int32_t> out_of_range{0, 1, 3}, not_triples{0, 1};
  EXPECT_THROW(w.write_triangles(0, x, y, out_of_range, {}), std::invalid_argument);
  EXPECT_THROW(w.write_triangles(0, x, y, not_triples, {}), std::invalid_argument);
  EXPECT_EQ(w.count(), 0);
  EXPECT_FALSE(std::filesystem::exists(tmp.path() / "s.xdmf"));
  w.close();
  EXPECT_THROW(w.write_points(0, x, y, {}), std::logic_error);
  H5Reader h5(tmp.path() / "s.h5");
  ASSERT_TRUE(h5.ok());
  EXPECT_EQ(h5.group_count(), 0u);
}

TEST(SnapshotWriter, RemovesTheIndexOfAnEarlierRun) {
  TempDir tmp;
  const auto stale = tmp.write("s.xdmf", "<Xdmf/>");
  SnapshotWriter w(tmp.path() / "s.h5", stale);
  EXPECT_FALSE(std::filesystem::exists(stale));
}

TEST(SnapshotWriter, ResumesAtTheRestartsState) {
  TempDir tmp;
  const auto h5 = tmp.path() / "s.h5", xdmf = tmp.path() / "s.xdmf";
  const std::vector<double> x{0.0, 1.0}, y{0.5, 0.5};
  nlohmann::json at_restart;
  std::string index_at_restart;
  {
    SnapshotWriter w(h5, xdmf);
    w.write_points(0.0, x, y, {});
    at_restart = w.state();
    index_at_restart = read_text(xdmf);
    w.write_points(1.0, x, y, {});  // after the restart: dropped on resume
    w.write_points(2.0, x, y, {});
  }
  {
    SnapshotWriter w(h5, xdmf, at_restart);
    EXPECT_EQ(w.count(), 1);
    EXPECT_EQ(read_text(xdmf), index_at_restart);
    w.write_points(1.5, x, y, {});
  }
  const H5Reader r(h5);
  ASSERT_TRUE(r.ok());
  EXPECT_EQ(r.group_count(), 2u);
  EXPECT_EQ(r.time_of("snapshot_000000"), 0.0);
  EXPECT_EQ(r.time_of("snapshot_000001"), 1.5);
  EXPECT_EQ(count_of(read_text(xdmf), "<Grid Name=\"snapshot_"), 2u);
}

TEST(SnapshotWriter, ResumingWithABadStateOrNoFileThrows) {
  TempDir tmp;
  EXPECT_THROW(SnapshotWriter(tmp.path() / "s.h5", tmp.path() / "s.xdmf", nlohmann::json::object()),
               std::runtime_error);
  EXPECT_THROW(SnapshotWriter(tmp.path() / "s.h5", tmp.path() / "s.xdmf",
                              {{"h5_ref", "s.h5"}, {"next_index", 0}, {"entries", nlohmann::json::array()}}),
               std::runtime_error);
}

}  // namespace
}  // namespace tf
