#pragma once
// The HDF5 C library's identifiers as owned handles, for the two files that use it
// (snapshot_writer.cpp, restart_file.cpp). Internal to core/output.
#include <stdexcept>
#include <string>

#include <hdf5.h>

namespace tf {

// An HDF5 identifier closed by its own close function; an invalid one throws at construction.
class H5Handle {
public:
  H5Handle(hid_t id, herr_t (*closer)(hid_t), const std::string& what) : id_(id), closer_(closer) {
    if (id_ < 0) throw std::runtime_error("HDF5: cannot " + what);
  }
  ~H5Handle() { closer_(id_); }
  H5Handle(const H5Handle&) = delete;
  H5Handle& operator=(const H5Handle&) = delete;
  hid_t get() const { return id_; }

private:
  hid_t id_;
  herr_t (*closer_)(hid_t);
};

inline void check(herr_t status, const std::string& what) {
  if (status < 0) throw std::runtime_error("HDF5: cannot " + what);
}

}  // namespace tf
