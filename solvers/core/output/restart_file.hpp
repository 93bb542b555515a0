#pragma once
// A run's restart file (restart.h5 in its run folder): everything a killed or paused run needs
// to go on exactly as if it had not stopped. One HDF5 file holding one dataset per named array
// (float64, uint8, uint32, int32, int64 or uint64 after the element type; an enum as its underlying
// type) and a string attribute "meta" with a JSON text (which run it belongs to, the folder's
// output positions). RestartWriter writes "<path>.tmp" and renames it onto <path> in commit(), so
// a kill while writing leaves the previous restart file whole.
#include <array>
#include <cstdint>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

#include <nlohmann/json.hpp>

namespace tf {

enum class RestartElement { f64, u8, u32, i32, i64, u64 };

template <class T>
constexpr RestartElement restart_element_of() {
  if constexpr (std::is_enum_v<T>) {
    return restart_element_of<std::underlying_type_t<T>>();
  } else if constexpr (std::is_same_v<T, double>) {
    return RestartElement::f64;
  } else if constexpr (std::is_same_v<T, std::uint8_t>) {
    return RestartElement::u8;
  } else if constexpr (std::is_same_v<T, std::uint32_t>) {
    return RestartElement::u32;
  } else if constexpr (std::is_same_v<T, std::int32_t>) {
    return RestartElement::i32;
  } else if constexpr (std::is_same_v<T, std::uint64_t>) {
    return RestartElement::u64;
  } else {
    static_assert(std::is_same_v<T, std::int64_t>, "restart arrays hold double, uint8, uint32, int32, int64 or uint64");
    return RestartElement::i64;
  }
}

// An array of fixed-size records (a triangle's 3 node indices, a 2-vector) is kept as the flat
// array of their components: RestartRecord<T> names the component type and count. Given here for
// std::array; a solver adds its own (PFEM: Eigen's 2-vectors).
template <class T>
struct RestartRecord {
  static constexpr bool is_record = false;
};

template <class U, std::size_t K>
struct RestartRecord<std::array<U, K>> {
  static constexpr bool is_record = true;
  using Component = U;
  static constexpr std::size_t size = K;
};

class RestartWriter {
public:
  // Creates "<path>.tmp"; throws std::runtime_error when it cannot.
  explicit RestartWriter(std::filesystem::path path);
  ~RestartWriter();  // without commit(), removes the .tmp: the previous restart file stays
  RestartWriter(const RestartWriter&) = delete;
  RestartWriter& operator=(const RestartWriter&) = delete;

  template <class T>
  void put(const std::string& name, const std::vector<T>& values) {
    if constexpr (RestartRecord<T>::is_record) {
      using R = RestartRecord<T>;
      static_assert(sizeof(T) == R::size * sizeof(typename R::Component), "a record is its components");
      put_raw(name, restart_element_of<typename R::Component>(), values.data(), values.size() * R::size);
    } else {
      put_raw(name, restart_element_of<T>(), values.data(), values.size());
    }
  }
  // Throws std::invalid_argument for a name given twice, std::runtime_error when HDF5 fails.
  void put_raw(const std::string& name, RestartElement type, const void* data, std::size_t n);
  // Closes the file and renames it onto the path; the meta text is written here.
  void commit(const nlohmann::json& meta);

private:
  std::filesystem::path path_, tmp_;
  long long file_ = -1;  // hid_t, kept out of this header
};

class RestartReader {
public:
  // Opens the file and reads its meta; std::runtime_error naming the file when it cannot.
  explicit RestartReader(std::filesystem::path path);
  ~RestartReader();
  RestartReader(const RestartReader&) = delete;
  RestartReader& operator=(const RestartReader&) = delete;

  const nlohmann::json& meta() const { return meta_; }
  template <class T>
  void get(const std::string& name, std::vector<T>& out) const {
    if constexpr (RestartRecord<T>::is_record) {
      using R = RestartRecord<T>;
      const RestartElement e = restart_element_of<typename R::Component>();
      const std::size_t n = size_of(name, e);
      if (n % R::size != 0)
        throw std::runtime_error(path_.string() + ": restart array '" + name + "' holds " +
                                 std::to_string(n) + " values, not records of " + std::to_string(R::size));
      out.resize(n / R::size);
      read_raw(name, e, out.data(), n);
    } else {
      out.resize(size_of(name, restart_element_of<T>()));
      read_raw(name, restart_element_of<T>(), out.data(), out.size());
    }
  }
  // The number of elements of an array, std::runtime_error naming the file and the array when it
  // is missing or of another element type.
  std::size_t size_of(const std::string& name, RestartElement type) const;
  // Reads the n elements size_of() gave into data.
  void read_raw(const std::string& name, RestartElement type, void* data, std::size_t n) const;
  const std::filesystem::path& path() const { return path_; }

private:
  std::filesystem::path path_;
  long long file_ = -1;
  nlohmann::json meta_;
};

// The restart file of a run folder.
inline std::filesystem::path restart_file_of(const std::filesystem::path& run_dir) { return run_dir / "restart.h5"; }

// A solver's state is one list of named fields, visited by these two for saving and loading
// (so the list is written once). Scalars are arrays of one.
struct RestartSave {
  RestartWriter& out;
  template <class T>
  void operator()(const std::string& name, const std::vector<T>& values) { out.put(name, values); }
  template <class T>
  void operator()(const std::string& name, const T& scalar) { out.put(name, std::vector<T>{scalar}); }
};

struct RestartLoad {
  const RestartReader& in;
  template <class T>
  void operator()(const std::string& name, std::vector<T>& values) { in.get(name, values); }
  template <class T>
  void operator()(const std::string& name, T& scalar) {
    std::vector<T> one;
    in.get(name, one);
    if (one.size() != 1)
      throw std::runtime_error(in.path().string() + ": '" + name + "' holds " +
                               std::to_string(one.size()) + " values, expected 1");
    scalar = one[0];
  }
};

// Every key of `expected` (a run's identity: run_folder.hpp's run_identity, or the part of it a
// branch keeps) has the same value in `meta`; else std::runtime_error naming the restart file,
// the key, both values and the rule that was broken.
void check_restart_matches(const std::filesystem::path& file, const nlohmann::json& meta,
                           const nlohmann::json& expected, const std::string& rule);

}  // namespace tf
