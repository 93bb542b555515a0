#include "core/output/restart_file.hpp"

#include <stdexcept>
#include <system_error>
#include <utility>

#include "core/output/h5_handle.hpp"

namespace tf {
namespace {

hid_t memory_type(RestartElement e) {
  switch (e) {
    case RestartElement::f64: return H5T_NATIVE_DOUBLE;
    case RestartElement::u8: return H5T_NATIVE_UINT8;
    case RestartElement::u32: return H5T_NATIVE_UINT32;
    case RestartElement::i32: return H5T_NATIVE_INT32;
    case RestartElement::i64: return H5T_NATIVE_INT64;
    case RestartElement::u64: return H5T_NATIVE_UINT64;
  }
  throw std::logic_error("unknown restart element type");
}

hid_t file_type(RestartElement e) {
  switch (e) {
    case RestartElement::f64: return H5T_IEEE_F64LE;
    case RestartElement::u8: return H5T_STD_U8LE;
    case RestartElement::u32: return H5T_STD_U32LE;
    case RestartElement::i32: return H5T_STD_I32LE;
    case RestartElement::i64: return H5T_STD_I64LE;
    case RestartElement::u64: return H5T_STD_U64LE;
  }
  throw std::logic_error("unknown restart element type");
}

constexpr const char* kMeta = "meta";

}  // namespace

RestartWriter::RestartWriter(std::filesystem::path path) : path_(std::move(path)) {
  tmp_ = path_;
  tmp_ += ".tmp";
  file_ = H5Fcreate(tmp_.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
  if (file_ < 0) throw std::runtime_error("HDF5: cannot create the restart file " + tmp_.string());
}

RestartWriter::~RestartWriter() {
  if (file_ < 0) return;
  H5Fclose(static_cast<hid_t>(file_));
  std::error_code ignored;
  std::filesystem::remove(tmp_, ignored);
}

void RestartWriter::put_raw(const std::string& name, RestartElement type, const void* data,
                            std::size_t n) {
  if (file_ < 0) throw std::logic_error("restart array written after commit");
  const hid_t file = static_cast<hid_t>(file_);
  if (H5Lexists(file, name.c_str(), H5P_DEFAULT) > 0)
    throw std::invalid_argument("restart array '" + name + "' written twice");
  const hsize_t dims[1] = {n};
  H5Handle space(H5Screate_simple(1, dims, nullptr), H5Sclose, "create the dataspace of " + name);
  H5Handle set(H5Dcreate2(file, name.c_str(), file_type(type), space.get(), H5P_DEFAULT, H5P_DEFAULT,
                          H5P_DEFAULT),
               H5Dclose, "create restart array " + name);
  if (n > 0)
    check(H5Dwrite(set.get(), memory_type(type), H5S_ALL, H5S_ALL, H5P_DEFAULT, data),
          "write restart array " + name);
}

void RestartWriter::commit(const nlohmann::json& meta) {
  if (file_ < 0) throw std::logic_error("restart file committed twice");
  const hid_t file = static_cast<hid_t>(file_);
  {
    const std::string text = meta.dump();
    H5Handle type(H5Tcopy(H5T_C_S1), H5Tclose, "copy the string type");
    check(H5Tset_size(type.get(), text.size() + 1), "size the meta text");
    H5Handle space(H5Screate(H5S_SCALAR), H5Sclose, "create a scalar dataspace");
    H5Handle attribute(H5Acreate2(file, kMeta, type.get(), space.get(), H5P_DEFAULT, H5P_DEFAULT),
                       H5Aclose, "create the meta attribute");
    check(H5Awrite(attribute.get(), type.get(), text.c_str()), "write the meta attribute");
  }
  file_ = -1;
  check(H5Fclose(file), "close the restart file " + tmp_.string());
  std::filesystem::rename(tmp_, path_);
}

RestartReader::RestartReader(std::filesystem::path path) : path_(std::move(path)) {
  if (!std::filesystem::exists(path_))
    throw std::runtime_error("no restart file " + path_.string());
  H5E_BEGIN_TRY {  // our message says what failed; HDF5's own error stack stays quiet
    file_ = H5Fopen(path_.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  } H5E_END_TRY;
  if (file_ < 0) throw std::runtime_error("HDF5: cannot open the restart file " + path_.string());
  const hid_t file = static_cast<hid_t>(file_);
  try {
    if (H5Aexists(file, kMeta) <= 0) throw std::runtime_error("no meta attribute");
    H5Handle attribute(H5Aopen(file, kMeta, H5P_DEFAULT), H5Aclose, "open the meta attribute");
    H5Handle type(H5Aget_type(attribute.get()), H5Tclose, "read the meta type");
    std::string text(H5Tget_size(type.get()), '\0');
    check(H5Aread(attribute.get(), type.get(), text.data()), "read the meta attribute");
    text.resize(text.find('\0') == std::string::npos ? text.size() : text.find('\0'));
    meta_ = nlohmann::json::parse(text);
  } catch (const std::exception& e) {
    H5Fclose(file);
    throw std::runtime_error(path_.string() + " is not a restart file: " + e.what());
  }
}

RestartReader::~RestartReader() {
  if (file_ >= 0) H5Fclose(static_cast<hid_t>(file_));
}

std::size_t RestartReader::size_of(const std::string& name, RestartElement type) const {
  const hid_t file = static_cast<hid_t>(file_);
  const std::string where = path_.string() + ": restart array '" + name + "'";
  if (H5Lexists(file, name.c_str(), H5P_DEFAULT) <= 0) throw std::runtime_error(where + " is missing");
  H5Handle set(H5Dopen2(file, name.c_str(), H5P_DEFAULT), H5Dclose, "open " + where);
  H5Handle stored(H5Dget_type(set.get()), H5Tclose, "read the type of " + where);
  if (H5Tequal(stored.get(), file_type(type)) <= 0)
    throw std::runtime_error(where + " has another element type than expected");
  H5Handle space(H5Dget_space(set.get()), H5Sclose, "read the shape of " + where);
  const hssize_t n = H5Sget_simple_extent_npoints(space.get());
  if (n < 0) throw std::runtime_error(where + ": unreadable shape");
  return static_cast<std::size_t>(n);
}

void RestartReader::read_raw(const std::string& name, RestartElement type, void* data, std::size_t n) const {
  if (n == 0) return;
  H5Handle set(H5Dopen2(static_cast<hid_t>(file_), name.c_str(), H5P_DEFAULT), H5Dclose,
               "open restart array " + name);
  check(H5Dread(set.get(), memory_type(type), H5S_ALL, H5S_ALL, H5P_DEFAULT, data),
        "read " + path_.string() + ": restart array " + name);
}

void check_restart_matches(const std::filesystem::path& file, const nlohmann::json& meta,
                           const nlohmann::json& expected, const std::string& rule) {
  for (const auto& [key, wanted] : expected.items()) {
    const nlohmann::json stored = meta.value(key, nlohmann::json());
    if (stored != wanted)
      throw std::runtime_error(file.string() + " belongs to another run: its " + key + " is " +
                               stored.dump() + ", this run's is " + wanted.dump() + " (" + rule + ")");
  }
}

}  // namespace tf
