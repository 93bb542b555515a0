#include "core/output/snapshot_writer.hpp"

#include <algorithm>
#include <array>
#include <cctype>
#include <charconv>
#include <cstdio>
#include <set>
#include <string_view>
#include <system_error>
#include <stdexcept>
#include <utility>

#include "core/output/atomic_file.hpp"
#include "core/output/h5_handle.hpp"

namespace tf {
namespace {

constexpr hsize_t kZeroChunk = 1 << 16;  // elements per chunk of the compressed z dataset

// Writes a float64 or int32 dataset of the given shape (rank 1 or 2) into `group`.
void write_dataset(hid_t group, const std::string& name, hid_t file_type, hid_t memory_type,
                   const void* data, std::vector<hsize_t> dims, bool compress = false) {
  H5Handle space(H5Screate_simple(static_cast<int>(dims.size()), dims.data(), nullptr), H5Sclose,
                 "create the dataspace of " + name);
  H5Handle properties(H5Pcreate(H5P_DATASET_CREATE), H5Pclose, "create properties of " + name);
  const bool empty = dims[0] == 0;
  if (compress && !empty && H5Zfilter_avail(H5Z_FILTER_DEFLATE) > 0) {
    std::vector<hsize_t> chunk = dims;
    chunk[0] = std::min(dims[0], kZeroChunk);
    check(H5Pset_chunk(properties.get(), static_cast<int>(chunk.size()), chunk.data()),
          "chunk " + name);
    check(H5Pset_deflate(properties.get(), 1), "compress " + name);
  }
  H5Handle set(H5Dcreate2(group, name.c_str(), file_type, space.get(), H5P_DEFAULT,
                          properties.get(), H5P_DEFAULT),
               H5Dclose, "create dataset " + name);
  if (!empty)
    check(H5Dwrite(set.get(), memory_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, data), "write " + name);
}

void write_doubles(hid_t group, const std::string& name, std::span<const double> values,
                   std::vector<hsize_t> dims, bool compress = false) {
  write_dataset(group, name, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, values.data(), std::move(dims),
                compress);
}

void write_time(hid_t group, double time) {
  H5Handle space(H5Screate(H5S_SCALAR), H5Sclose, "create a scalar dataspace");
  H5Handle attribute(H5Acreate2(group, "time", H5T_IEEE_F64LE, space.get(), H5P_DEFAULT, H5P_DEFAULT),
                     H5Aclose, "create the time attribute");
  check(H5Awrite(attribute.get(), H5T_NATIVE_DOUBLE, &time), "write the time attribute");
}

bool valid_field_name(const std::string& name) {
  static const std::set<std::string> kReserved{"x", "y", "z", "triangles"};
  if (name.empty() || kReserved.count(name)) return false;
  for (unsigned char c : name)
    if (!std::isalnum(c) && c != '_') return false;
  return true;
}

void check_snapshot(std::span<const double> x, std::span<const double> y,
                    std::optional<std::span<const std::int32_t>> triangles,
                    const std::vector<PointField>& fields) {
  const std::size_t n = x.size();
  if (y.size() != n)
    throw std::invalid_argument("snapshot with " + std::to_string(n) + " x but " +
                                std::to_string(y.size()) + " y coordinates");
  std::set<std::string> names;
  for (const auto& f : fields) {
    if (!valid_field_name(f.name))
      throw std::invalid_argument("snapshot field name '" + f.name +
                                  "': expected letters, digits and '_', not x, y, z or triangles");
    if (!names.insert(f.name).second)
      throw std::invalid_argument("snapshot field '" + f.name + "' given twice");
    if (f.components != 1 && f.components != 2)
      throw std::invalid_argument("snapshot field '" + f.name + "': components must be 1 or 2");
    if (f.values.size() != n * static_cast<std::size_t>(f.components))
      throw std::invalid_argument("snapshot field '" + f.name + "' has " +
                                  std::to_string(f.values.size()) + " values for " +
                                  std::to_string(n) + " points");
  }
  if (!triangles) return;
  if (triangles->size() % 3 != 0)
    throw std::invalid_argument("triangle list of " + std::to_string(triangles->size()) +
                                " indices, not a multiple of 3");
  for (std::int32_t i : *triangles)
    if (i < 0 || static_cast<std::size_t>(i) >= n)
      throw std::invalid_argument("triangle node index " + std::to_string(i) + " outside 0.." +
                                  std::to_string(n) + "-1");
}

std::string xml_escape(const std::string& s) {
  std::string out;
  for (char c : s) {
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

// Shortest text that reads back as the same double.
std::string format_double(double v) {
  std::array<char, 32> text{};
  const auto end = std::to_chars(text.data(), text.data() + text.size(), v).ptr;
  return std::string(text.data(), end);
}

// What the XDMF index says about one snapshot.
struct SnapshotEntry {
  std::string group;
  double time = 0;
  std::size_t n_points = 0;
  std::optional<std::size_t> n_triangles;  // absent: a point cloud
  std::vector<std::pair<std::string, int>> fields;  // name, components
};

void to_json(nlohmann::json& j, const SnapshotEntry& e) {
  j = {{"group", e.group}, {"time", e.time}, {"n_points", e.n_points}, {"fields", e.fields}};
  j["n_triangles"] = e.n_triangles ? nlohmann::json(*e.n_triangles) : nlohmann::json(nullptr);
}

void from_json(const nlohmann::json& j, SnapshotEntry& e) {
  j.at("group").get_to(e.group);
  j.at("time").get_to(e.time);
  j.at("n_points").get_to(e.n_points);
  j.at("fields").get_to(e.fields);
  const auto& m = j.at("n_triangles");
  e.n_triangles = m.is_null() ? std::nullopt : std::optional<std::size_t>(m.get<std::size_t>());
}

// The index of a group named snapshot_NNNNNN, or -1 for any other name.
long snapshot_index(const char* name) {
  long index = -1;
  const std::string_view s(name);
  constexpr std::string_view kPrefix = "snapshot_";
  if (!s.starts_with(kPrefix)) return -1;
  const auto digits = s.substr(kPrefix.size());
  const auto [end, error] = std::from_chars(digits.data(), digits.data() + digits.size(), index);
  return error == std::errc() && end == digits.data() + digits.size() ? index : -1;
}

// Writes the XML of one snapshot's grid; `depth` is the nesting level for indentation.
class GridXml {
public:
  GridXml(const SnapshotEntry& e, const std::string& h5_ref)
      : e_(e), h5_ref_(h5_ref), n_(std::to_string(e.n_points)) {}

  std::string build() {
    line(3, "<Grid Name=\"" + e_.group + "\" GridType=\"Uniform\">");
    line(4, "<Time Value=\"" + format_double(e_.time) + "\"/>");
    if (e_.n_triangles) {
      const std::string m = std::to_string(*e_.n_triangles);
      line(4, "<Topology TopologyType=\"Triangle\" NumberOfElements=\"" + m + "\">");
      hdf_item(5, "triangles", m + " 3", true);
      line(4, "</Topology>");
    } else {  // readers number the points 0..n-1 themselves
      line(4, "<Topology TopologyType=\"Polyvertex\" NumberOfElements=\"" + n_ + "\"/>");
    }
    line(4, "<Geometry GeometryType=\"X_Y_Z\">");
    for (const char* c : {"x", "y", "z"}) hdf_item(5, c, n_, false);
    line(4, "</Geometry>");
    for (const auto& [name, components] : e_.fields) {
      line(4, "<Attribute Name=\"" + name + "\" AttributeType=\"" +
                  (components == 1 ? "Scalar" : "Vector") + "\" Center=\"Node\">");
      hdf_item(5, name, components == 1 ? n_ : n_ + " 2", false);
      line(4, "</Attribute>");
    }
    line(3, "</Grid>");
    return xml_;
  }

private:
  void line(int depth, const std::string& text) {
    xml_ += std::string(static_cast<std::size_t>(2 * depth), ' ') + text + "\n";
  }

  void hdf_item(int depth, const std::string& dataset, const std::string& dims, bool integers) {
    line(depth, "<DataItem Dimensions=\"" + dims + "\" NumberType=\"" +
                    (integers ? "Int\" Precision=\"4\"" : "Float\" Precision=\"8\"") +
                    " Format=\"HDF\">" + h5_ref_ + ":/" + e_.group + "/" + dataset + "</DataItem>");
  }

  const SnapshotEntry& e_;
  const std::string& h5_ref_;
  const std::string n_;
  std::string xml_;
};

}  // namespace

struct SnapshotWriter::Impl {
  std::filesystem::path xdmf_path;
  std::string h5_ref;  // the HDF5 file as the XDMF names it (relative to the XDMF's folder)
  hid_t file = H5I_INVALID_HID;
  int next_index = 0;  // group numbers are never reused, even after a failed write
  std::vector<SnapshotEntry> entries;

  void write_index() const {
    std::string x = "<?xml version=\"1.0\" ?>\n<Xdmf Version=\"3.0\">\n  <Domain>\n";
    x += "    <Grid Name=\"snapshots\" GridType=\"Collection\" CollectionType=\"Temporal\">\n";
    for (const auto& e : entries) x += GridXml(e, h5_ref).build();
    x += "    </Grid>\n  </Domain>\n</Xdmf>\n";
    write_file_atomically(xdmf_path, x);
  }
};

SnapshotWriter::SnapshotWriter(std::filesystem::path h5_path, std::filesystem::path xdmf_path)
    : impl_(std::make_unique<Impl>()) {
  impl_->xdmf_path = std::move(xdmf_path);
  const auto xdmf_dir = std::filesystem::absolute(impl_->xdmf_path).parent_path();
  const auto h5_abs = std::filesystem::absolute(h5_path);
  const auto relative = h5_abs.lexically_relative(xdmf_dir);
  impl_->h5_ref = xml_escape((relative.empty() ? h5_abs : relative).string());
  std::filesystem::remove(impl_->xdmf_path);
  impl_->file = H5Fcreate(h5_path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
  if (impl_->file < 0) throw std::runtime_error("HDF5: cannot create " + h5_path.string());
}

SnapshotWriter::SnapshotWriter(std::filesystem::path h5_path, std::filesystem::path xdmf_path,
                               const nlohmann::json& state)
    : impl_(std::make_unique<Impl>()) {
  impl_->xdmf_path = std::move(xdmf_path);
  try {
    state.at("h5_ref").get_to(impl_->h5_ref);
    state.at("next_index").get_to(impl_->next_index);
    state.at("entries").get_to(impl_->entries);
  } catch (const nlohmann::json::exception& e) {
    throw std::runtime_error("cannot resume " + h5_path.string() + ": bad restart state (" + e.what() + ")");
  }
  H5E_BEGIN_TRY {  // our message says what failed; HDF5's own error stack stays quiet
    impl_->file = H5Fopen(h5_path.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
  } H5E_END_TRY;
  if (impl_->file < 0) throw std::runtime_error("HDF5: cannot open " + h5_path.string() + " to resume it");
  try {
    std::vector<std::string> groups;
    check(H5Literate(impl_->file, H5_INDEX_NAME, H5_ITER_NATIVE, nullptr,
                     [](hid_t, const char* name, const H5L_info_t*, void* data) -> herr_t {
                       static_cast<std::vector<std::string>*>(data)->emplace_back(name);
                       return 0;
                     },
                     &groups),
          "list the groups of " + h5_path.string());
    for (const auto& name : groups)  // those written after the restart
      if (snapshot_index(name.c_str()) >= impl_->next_index)
        check(H5Ldelete(impl_->file, name.c_str(), H5P_DEFAULT), "delete " + name + " to resume");
    count_ = static_cast<int>(impl_->entries.size());
    impl_->write_index();
  } catch (...) {
    close();
    throw;
  }
}

nlohmann::json SnapshotWriter::state() const {
  return {{"h5_ref", impl_->h5_ref}, {"next_index", impl_->next_index}, {"entries", impl_->entries}};
}

SnapshotWriter::~SnapshotWriter() { close(); }

void SnapshotWriter::close() {
  if (impl_->file >= 0) H5Fclose(std::exchange(impl_->file, H5I_INVALID_HID));
}

void SnapshotWriter::write_points(double time, std::span<const double> x, std::span<const double> y,
                                  const std::vector<PointField>& fields) {
  write(time, x, y, std::nullopt, fields);
}

void SnapshotWriter::write_triangles(double time, std::span<const double> x,
                                     std::span<const double> y,
                                     std::span<const std::int32_t> triangles,
                                     const std::vector<PointField>& fields) {
  write(time, x, y, triangles, fields);
}

void SnapshotWriter::write(double time, std::span<const double> x, std::span<const double> y,
                           std::optional<std::span<const std::int32_t>> triangles,
                           const std::vector<PointField>& fields) {
  if (impl_->file < 0) throw std::logic_error("snapshot written after SnapshotWriter::close()");
  check_snapshot(x, y, triangles, fields);

  SnapshotEntry entry;
  char name[32];
  std::snprintf(name, sizeof name, "snapshot_%06d", impl_->next_index++);
  entry.group = name;
  entry.time = time;
  entry.n_points = x.size();
  const hsize_t n = x.size();
  {
    H5Handle group(H5Gcreate2(impl_->file, name, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), H5Gclose,
                   std::string("create group ") + name);
    write_time(group.get(), time);
    write_doubles(group.get(), "x", x, {n});
    write_doubles(group.get(), "y", y, {n});
    const std::vector<double> zeros(x.size(), 0.0);
    write_doubles(group.get(), "z", zeros, {n}, true);
    if (triangles) {
      const hsize_t m = triangles->size() / 3;
      write_dataset(group.get(), "triangles", H5T_STD_I32LE, H5T_NATIVE_INT32, triangles->data(),
                    {m, 3});
      entry.n_triangles = static_cast<std::size_t>(m);
    }
    for (const auto& f : fields) {
      std::vector<hsize_t> dims{n};
      if (f.components == 2) dims.push_back(2);
      write_doubles(group.get(), f.name, f.values, dims);
      entry.fields.emplace_back(f.name, f.components);
    }
  }
  check(H5Fflush(impl_->file, H5F_SCOPE_LOCAL), "flush the snapshot file");
  impl_->entries.push_back(std::move(entry));
  impl_->write_index();
  ++count_;
}

}  // namespace tf
