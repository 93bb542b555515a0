#pragma once
// Field snapshots in one HDF5 file (our only wrapper of the HDF5 C library) with an XDMF index
// that ParaView opens. Each snapshot is a group /snapshot_NNNNNN holding x, y (points), optional
// triangles (int32, 3 per element) and one dataset per field. The file is flushed after each
// snapshot and the XDMF index is rewritten atomically, so a killed run keeps every snapshot
// written before it.
//
// Layout of a group: attribute "time" (float64, scene clock, s); datasets x, y and z (float64,
// n; z is all zeros, deflate-compressed, for the XDMF X_Y_Z geometry); triangles (int32, m x 3)
// for a mesh; one dataset per field named after it (float64, n for a scalar, n x 2 for a
// vector). The XDMF (version 3) holds one temporal collection; a point snapshot is a Polyvertex
// grid, a mesh a Triangle grid; fields are node-centred Scalar or Vector attributes.
// ParaView: open the .xdmf with its "XDMF Reader" (checked with ParaView 5.11: points, triangles,
// scalars and 2-vectors, shown as (vx, vy, 0)); its Xdmf3 readers do not read X_Y_Z geometry.
#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace tf {

struct PointField {
  std::string name;                // letters, digits and '_'; not x, y, z or triangles
  std::span<const double> values;  // n_points * components
  int components = 1;              // 1 scalar, 2 vector
};

class SnapshotWriter {
public:
  // Creates (truncates) the HDF5 file and removes an XDMF index left by an earlier run; the
  // index is written with the first snapshot. Throws std::runtime_error when the file cannot be
  // created.
  SnapshotWriter(std::filesystem::path h5_path, std::filesystem::path xdmf_path);
  // Resumes the file of a killed or paused run at its state() of the restart: snapshots
  // written after it are deleted and the index rewritten. Throws std::runtime_error when the
  // file cannot be opened or the state is malformed.
  SnapshotWriter(std::filesystem::path h5_path, std::filesystem::path xdmf_path,
                 const nlohmann::json& state);
  ~SnapshotWriter();
  SnapshotWriter(const SnapshotWriter&) = delete;
  SnapshotWriter& operator=(const SnapshotWriter&) = delete;

  // Particles: a point cloud (XDMF Polyvertex).
  // Throws std::invalid_argument for mismatched sizes or a bad field name (nothing is written
  // then), std::runtime_error when HDF5 fails, std::logic_error after close().
  void write_points(double time, std::span<const double> x, std::span<const double> y,
                    const std::vector<PointField>& fields);
  // PFEM: a triangle mesh; triangles holds 3 node indices per element (0-based, < x.size()).
  void write_triangles(double time, std::span<const double> x, std::span<const double> y,
                       std::span<const std::int32_t> triangles, const std::vector<PointField>& fields);
  void close();
  int count() const { return count_; }
  // What a restart needs to resume this file: the snapshots written so far as the index lists them.
  nlohmann::json state() const;

private:
  void write(double time, std::span<const double> x, std::span<const double> y,
             std::optional<std::span<const std::int32_t>> triangles, const std::vector<PointField>& fields);

  struct Impl;                  // HDF5 handles stay out of this header
  std::unique_ptr<Impl> impl_;
  int count_ = 0;
};

}  // namespace tf
