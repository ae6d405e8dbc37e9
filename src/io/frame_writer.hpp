#pragma once
// Frame output for ParaView and renderers: one HDF5 file per frame plus an XDMF time series.
//
// directory/frame_<index, 6 digits>.h5 (written collectively, to .tmp then renamed):
//   /<species>/<field>        float32 (default) or float64; (N,) for scalars, (N, c) otherwise;
//                             attributes unit, description
//   /<species>/id             uint64 (N,)
//   /<species>/connectivity   int64 (N,) = 0..N-1 (ParaView's Xdmf3 reader needs it for cells)
//   /<species>/owner_rank     int32 (N,), when FrameSettings::write_owner_rank
//   attributes: format "tfsph-frame", time, step, frame_index; per group: count
// directory/frames.xmf: XDMF 3 with one Temporal collection per species, Polyvertex topology,
// Geometry XYZ from `position` and every other dataset as a Node attribute. Rewritten
// atomically after each frame and lists every frame so far (after a restart, the frames already
// in the directory with a smaller index). Species with no particles in a frame are skipped.
#include <mpi.h>

#include <cstdint>
#include <string>
#include <vector>

#include "particles/particle_set.hpp"

namespace tfsph {

enum class OutputPrecision { kFloat32, kFloat64 };

struct FrameSettings {
  OutputPrecision precision = OutputPrecision::kFloat32;
  // kOutput fields to write (stored, or computed on output: FieldRegistry::declare_computed); empty = all. Names apply to every species that has the field; a
  // name no species declares for output is an Error listing the valid names.
  std::vector<std::string> fields;
  std::string geometry_field = "position";  // always written
  bool write_owner_rank = true;
};

// Parse the deck's output.precision value ("float32" | "float64"); Error otherwise.
OutputPrecision parse_output_precision(const std::string& text);

// "frame_<index, 6 digits>.h5"
std::string frame_file_name(int frame_index);

class FrameWriter {
 public:
  FrameWriter(std::string directory, FrameSettings settings);

  // Collective. Writes frame `frame_index` (>= 0) and rewrites frames.xmf. Only owned particles
  // are written. Throws tfsph::Error on every rank on failure.
  void write(MPI_Comm comm, int frame_index, double time, std::uint64_t step,
             const std::vector<const ParticleSet*>& species);

  // Collective check of the field selection against these species (write() does it too).
  void validate(MPI_Comm comm, const std::vector<const ParticleSet*>& species) const;

  const std::string& directory() const { return directory_; }

  // What frames.xmf lists about one frame (rank 0 keeps these).
  struct FieldRecord {
    std::string name;
    int components = 1;
    int precision_bytes = 4;
  };
  struct SpeciesRecord {
    std::string name;
    std::uint64_t count = 0;
    std::vector<FieldRecord> datasets;  // field datasets, id, owner_rank (not connectivity)
  };
  struct FrameRecord {
    int index = 0;
    double time = 0.0;
    std::vector<SpeciesRecord> species;
  };

 private:
  void scan_existing_frames();
  std::string xdmf_text() const;

  std::string directory_;
  FrameSettings settings_;
  bool scanned_ = false;
  std::vector<FrameRecord> frames_;  // rank 0 only, ascending index
};

}  // namespace tfsph
