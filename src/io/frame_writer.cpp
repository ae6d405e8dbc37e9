#include "io/frame_writer.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <cstdio>
#include <filesystem>
#include <regex>
#include <set>
#include <sstream>

#include "core/error.hpp"
#include "core/log.hpp"
#include "io/hdf5_util.hpp"

namespace tfsph {

namespace fs = std::filesystem;

namespace {

constexpr const char* kFrameFormat = "tfsph-frame";
constexpr const char* kXdmfName = "frames.xmf";
const std::set<std::string> kReservedNames = {"id", "connectivity", "owner_rank"};

struct SpeciesPlan {
  const ParticleSet* set = nullptr;
  std::vector<FieldId> fields;  // geometry first
  std::vector<ComputedFieldId> computed;  // written after the stored fields
  std::uint64_t local = 0, offset = 0, total = 0, max_local = 0;
};

std::string join(const std::vector<std::string>& names) {
  std::string text;
  for (const auto& name : names) text += (text.empty() ? "" : ", ") + name;
  return text;
}

bool selected(const FrameSettings& settings, const std::string& field) {
  return settings.fields.empty() || std::find(settings.fields.begin(), settings.fields.end(), field) != settings.fields.end();
}

void check_storable(const std::string& field, const std::string& species) {
  if (kReservedNames.count(field) || !h5::valid_link_name(field))
    fail("frame output: field name '" + field + "' of species " + species + " is reserved or not storable");
}

// Fields of `set` to write: the geometry field, then the selected kOutput fields in registry order.
std::vector<FieldId> select_fields(const ParticleSet& set, const FrameSettings& settings) {
  const FieldRegistry& registry = set.fields();
  const std::string name = species_name(set.species());
  const FieldId geometry = registry.find(settings.geometry_field);
  if (geometry < 0 || registry.spec(geometry).components != 3)
    fail("frame output: species " + name + " has no 3-component field '" + settings.geometry_field +
         "' for the geometry");
  std::vector<FieldId> fields = {geometry};
  for (FieldId f : registry.with(kOutput)) {
    if (f == geometry) continue;
    const std::string& field = registry.spec(f).name;
    if (!selected(settings, field)) continue;
    check_storable(field, name);
    fields.push_back(f);
  }
  return fields;
}

// The selected computed output fields of `set`, in declaration order; each needs its compute.
std::vector<ComputedFieldId> select_computed(const ParticleSet& set, const FrameSettings& settings) {
  const std::string name = species_name(set.species());
  std::vector<ComputedFieldId> fields;
  const auto& computed = set.fields().computed();
  for (size_t k = 0; k < computed.size(); ++k) {
    const std::string& field = computed[k].spec.name;
    if (!selected(settings, field)) continue;
    check_storable(field, name);
    if (!computed[k].compute)
      fail("frame output: computed field '" + field + "' of species " + name + " has no compute function attached");
    fields.push_back(ComputedFieldId{static_cast<int>(k)});
  }
  return fields;
}

void check_selection(const std::vector<const ParticleSet*>& species, const FrameSettings& settings) {
  std::set<std::string> valid;
  std::set<Species> seen;
  for (const ParticleSet* set : species) {
    if (set == nullptr) fail("frame output: null species");
    if (!seen.insert(set->species()).second)
      fail(std::string("frame output: species '") + species_name(set->species()) + "' passed twice");
    for (FieldId f : set->fields().with(kOutput)) valid.insert(set->fields().spec(f).name);
    for (const auto& c : set->fields().computed()) valid.insert(c.spec.name);
    valid.insert(settings.geometry_field);
  }
  for (const auto& name : settings.fields)
    if (!valid.count(name))
      fail("output.frame_fields: unknown field '" + name + "'; valid names: " +
           join(std::vector<std::string>(valid.begin(), valid.end())));
}

std::string xml_escape(const std::string& text) {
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

const char* attribute_type(int components) {
  switch (components) {
    case 1: return "Scalar";
    case 3: return "Vector";
    case 6: return "Tensor6";
    case 9: return "Tensor";
    default: return "Matrix";
  }
}

// Round to float as IEEE 754 does; a plain cast of a double beyond the float range is undefined
// behaviour in C++, so overflow to infinity is done here explicitly.
float narrow_to_float(double x) {
  constexpr float kMax = std::numeric_limits<float>::max();
  constexpr double kOverflow = static_cast<double>(kMax) + 0x1p103;  // FLT_MAX + half an ulp rounds to inf
  if (std::isfinite(x) && std::fabs(x) > static_cast<double>(kMax)) {
    const float magnitude = std::fabs(x) >= kOverflow ? std::numeric_limits<float>::infinity() : kMax;
    return x > 0 ? magnitude : -magnitude;
  }
  return static_cast<float>(x);
}

int species_order(const std::string& name) {
  for (Species s : {Species::kFilm, Species::kBulk})
    if (name == species_name(s)) return static_cast<int>(s);
  return 100;
}

// Rank 0, serial: what an existing frame file holds, for frames.xmf. nullopt if unreadable.
std::optional<FrameWriter::FrameRecord> read_frame_record(const std::string& path, int index) {
  const h5::Context ctx("frame '" + path + "'");
  try {
    if (H5Fis_hdf5(path.c_str()) <= 0) return std::nullopt;
    h5::Handle access = h5::file_access(ctx, std::nullopt);
    h5::Handle file = ctx.own(H5Fopen(path.c_str(), H5F_ACC_RDONLY, access.get()), "open");
    const auto format = h5::read_string_attribute(ctx, file.get(), "format");
    if (!format || *format != kFrameFormat) return std::nullopt;
    FrameWriter::FrameRecord record;
    record.index = index;
    record.time = h5::read_double_attribute(ctx, file.get(), "time");
    for (const auto& group_name : h5::child_names(ctx, file.get())) {
      h5::Handle group = ctx.own(H5Gopen2(file.get(), group_name.c_str(), H5P_DEFAULT), "open group");
      FrameWriter::SpeciesRecord species;
      species.name = group_name;
      species.count = h5::read_uint_attribute(ctx, group.get(), "count");
      for (const auto& name : h5::child_names(ctx, group.get())) {
        if (name == "connectivity") continue;
        h5::Handle dataset = ctx.own(H5Dopen2(group.get(), name.c_str(), H5P_DEFAULT), "open dataset");
        const auto shape = h5::dataset_shape(ctx, dataset.get());
        h5::Handle type = ctx.own(H5Dget_type(dataset.get()), "H5Dget_type");
        if (shape.empty() || shape.size() > 2 || shape[0] != species.count) return std::nullopt;
        species.datasets.push_back({name, shape.size() == 2 ? static_cast<int>(shape[1]) : 1,
                                    static_cast<int>(H5Tget_size(type.get()))});
      }
      record.species.push_back(std::move(species));
    }
    return record;
  } catch (const Error&) {
    return std::nullopt;
  }
}

}  // namespace

OutputPrecision parse_output_precision(const std::string& text) {
  if (text == "float32") return OutputPrecision::kFloat32;
  if (text == "float64") return OutputPrecision::kFloat64;
  fail("output.precision must be float32 or float64, not '" + text + "'");
}

std::string frame_file_name(int frame_index) {
  char name[64];
  std::snprintf(name, sizeof name, "frame_%06d.h5", frame_index);
  return name;
}

FrameWriter::FrameWriter(std::string directory, FrameSettings settings)
    : directory_(std::move(directory)), settings_(std::move(settings)) {}

void FrameWriter::validate(MPI_Comm comm, const std::vector<const ParticleSet*>& species) const {
  run_collective(comm, [&] {
    check_selection(species, settings_);
    for (const ParticleSet* set : species) {
      (void)select_fields(*set, settings_);
      (void)select_computed(*set, settings_);
    }
  });
}

void FrameWriter::scan_existing_frames() {
  static const std::regex frame_name(R"(frame_(\d{6,})\.h5)");
  static const std::regex temporary_name(R"(frame_\d{6,}\.h5\.tmp)");
  std::error_code error;
  for (const auto& entry : fs::directory_iterator(directory_, error)) {
    std::smatch match;
    const std::string name = entry.path().filename().string();
    if (std::regex_match(name, temporary_name)) {  // left by an interrupted run
      fs::remove(entry.path(), error);
      continue;
    }
    if (!std::regex_match(name, match, frame_name)) continue;
    const long index = std::stol(match[1].str());
    if (index > 2147483647L) continue;
    if (auto record = read_frame_record(entry.path().string(), static_cast<int>(index)))
      frames_.push_back(std::move(*record));
    else
      Log::rank_error("warning: '" + entry.path().string() + "' is not a readable tfsph frame; left out of " + kXdmfName);
  }
  std::sort(frames_.begin(), frames_.end(), [](const FrameRecord& a, const FrameRecord& b) { return a.index < b.index; });
}

std::string FrameWriter::xdmf_text() const {
  std::vector<std::string> species_names;
  for (const auto& frame : frames_)
    for (const auto& species : frame.species)
      if (std::find(species_names.begin(), species_names.end(), species.name) == species_names.end())
        species_names.push_back(species.name);
  std::stable_sort(species_names.begin(), species_names.end(),
                   [](const std::string& a, const std::string& b) { return species_order(a) < species_order(b); });

  std::ostringstream out;
  out << "<?xml version=\"1.0\" encoding=\"utf-8\"?>\n"
      << "<Xdmf xmlns:xi=\"http://www.w3.org/2001/XInclude\" Version=\"3.0\">\n"
      << " <Domain>\n";
  for (const auto& species_name_text : species_names) {
    const std::string species = xml_escape(species_name_text);
    out << "  <Grid Name=\"" << species << "\" GridType=\"Collection\" CollectionType=\"Temporal\">\n";
    for (const auto& frame : frames_) {
      auto found = std::find_if(frame.species.begin(), frame.species.end(),
                                [&](const SpeciesRecord& s) { return s.name == species_name_text; });
      if (found == frame.species.end() || found->count == 0) continue;
      const std::string n = std::to_string(found->count);
      const std::string file = frame_file_name(frame.index);
      auto item = [&](const std::string& dataset, int components, const char* number_type, int precision) {
        std::ostringstream s;
        s << "<DataItem Dimensions=\"" << n;
        if (components > 1) s << ' ' << components;
        s << "\" NumberType=\"" << number_type << "\" Precision=\"" << precision << "\" Format=\"HDF\">" << file
          << ":/" << species << "/" << xml_escape(dataset) << "</DataItem>";
        return s.str();
      };
      out << "   <Grid Name=\"" << species << "_" << frame.index << "\" GridType=\"Uniform\">\n"
          << "    <Time Value=\"" << h5::shortest(frame.time) << "\"/>\n"
          << "    <Topology TopologyType=\"Polyvertex\" NumberOfElements=\"" << n << "\" NodesPerElement=\"1\">\n"
          << "     " << item("connectivity", 1, "Int", 8) << "\n"
          << "    </Topology>\n";
      for (const auto& dataset : found->datasets) {
        if (dataset.name != settings_.geometry_field) continue;
        out << "    <Geometry GeometryType=\"XYZ\">\n"
            << "     " << item(dataset.name, 3, "Float", dataset.precision_bytes) << "\n"
            << "    </Geometry>\n";
      }
      for (const auto& dataset : found->datasets) {
        if (dataset.name == settings_.geometry_field) continue;
        const char* number_type = dataset.name == "id" ? "UInt" : dataset.name == "owner_rank" ? "Int" : "Float";
        out << "    <Attribute Name=\"" << xml_escape(dataset.name) << "\" AttributeType=\""
            << attribute_type(dataset.components) << "\" Center=\"Node\">\n"
            << "     " << item(dataset.name, dataset.components, number_type, dataset.precision_bytes) << "\n"
            << "    </Attribute>\n";
      }
      out << "   </Grid>\n";
    }
    out << "  </Grid>\n";
  }
  out << " </Domain>\n</Xdmf>\n";
  return out.str();
}

void FrameWriter::write(MPI_Comm comm, int frame_index, double time, std::uint64_t step,
                        const std::vector<const ParticleSet*>& species) {
  ScopedEvent event("FrameWrite");
  h5::silence_errors();
  int rank = 0, size = 1;
  MPI_Comm_rank(comm, &rank);
  MPI_Comm_size(comm, &size);
  const std::string file_name = frame_index >= 0 ? frame_file_name(frame_index) : std::string("frame_invalid.h5");
  const std::string final_path = (fs::path(directory_) / file_name).string();
  const h5::Context ctx("frame '" + final_path + "'");

  std::vector<SpeciesPlan> plans;
  run_collective(comm, [&] {
    if (frame_index < 0) fail("frame output: negative frame index " + std::to_string(frame_index));
    check_selection(species, settings_);
    for (const ParticleSet* set : species)
      plans.push_back({set, select_fields(*set, settings_), select_computed(*set, settings_)});
  });

  const std::size_t n_species = plans.size();
  std::vector<std::uint64_t> local(n_species), offset(n_species, 0), total(n_species), max_local(n_species);
  for (std::size_t s = 0; s < n_species; ++s) local[s] = plans[s].set->n_owned();
  if (n_species > 0) {
    const int n = static_cast<int>(n_species);
    MPI_Exscan(local.data(), offset.data(), n, MPI_UINT64_T, MPI_SUM, comm);
    if (rank == 0) std::fill(offset.begin(), offset.end(), 0);
    MPI_Allreduce(local.data(), total.data(), n, MPI_UINT64_T, MPI_SUM, comm);
    MPI_Allreduce(local.data(), max_local.data(), n, MPI_UINT64_T, MPI_MAX, comm);
  }
  for (std::size_t s = 0; s < n_species; ++s) {
    plans[s].local = local[s];
    plans[s].offset = offset[s];
    plans[s].total = total[s];
    plans[s].max_local = max_local[s];
  }

  run_collective(comm, [&] {
    if (rank != 0) return;
    std::error_code error;
    fs::create_directories(directory_, error);
    if (error) ctx.fail("cannot create directory '" + directory_ + "': " + error.message());
  });

  const bool single = settings_.precision == OutputPrecision::kFloat32;
  const hid_t file_float = single ? H5T_IEEE_F32LE : H5T_IEEE_F64LE;
  const int float_bytes = single ? 4 : 8;
  FrameRecord record;
  record.index = frame_index;
  record.time = time;
  h5::publish_through_temporary(comm, ctx, final_path, false, [&](const std::string& temporary) {
    {
      h5::Handle file, transfer;
      run_collective(comm, [&] {
        h5::Handle access = h5::file_access(ctx, comm);
        transfer = h5::collective_transfer(ctx);
        file = ctx.own(H5Fcreate(temporary.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, access.get()), "create");
      });
      for (const auto& plan : plans) {
        if (plan.total == 0) continue;  // nothing to show
        const std::string name = species_name(plan.set->species());
        SpeciesRecord species_record{name, plan.total, {}};
        h5::Handle group;
        run_collective(comm, [&] {
          group = ctx.own(H5Gcreate2(file.get(), name.c_str(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), "create group " + name);
        });
        auto write = [&](const std::string& dataset, hid_t file_type, hid_t mem_type, std::size_t bytes,
                         const void* buffer, int components) {
          h5::write_dataset_collective(comm, ctx, group.get(), dataset, file_type, mem_type, bytes, buffer, plan.offset,
                                       plan.local, plan.total, plan.max_local, components, transfer.get());
        };
        for (FieldId f : plan.fields) {
          const FieldSpec& spec = plan.set->fields().spec(f);
          const int components = spec.components == 1 ? 0 : spec.components;  // scalars as (N,)
          const double* values = plan.set->data(f);
          if (single) {
            const std::size_t count = plan.local * static_cast<std::size_t>(spec.components);
            std::vector<float> converted;
            run_collective(comm, [&] {  // the allocation may fail on one rank
              converted.resize(count);
              std::transform(values, values + count, converted.begin(), narrow_to_float);
            });
            write(spec.name, file_float, H5T_NATIVE_FLOAT, sizeof(float), converted.data(), components);
          } else {
            write(spec.name, file_float, H5T_NATIVE_DOUBLE, sizeof(double), values, components);
          }
          species_record.datasets.push_back({spec.name, spec.components, float_bytes});
        }
        // Computed fields: no stored array; float32 frames compute them in chunks straight into
        // the converted buffer, so a frame needs no more memory for them than for a stored field.
        for (ComputedFieldId f : plan.computed) {
          const ComputedField& field = plan.set->fields().computed(f);
          const int components = field.spec.components == 1 ? 0 : field.spec.components;
          const std::size_t c = static_cast<std::size_t>(field.spec.components);
          if (single) {
            std::vector<float> converted;
            run_collective(comm, [&] {
              converted.resize(plan.local * c);
              constexpr std::size_t kChunk = 4096;
              std::vector<double> chunk(std::min<std::size_t>(kChunk, plan.local) * c);
              for (std::size_t first = 0; first < plan.local; first += kChunk) {
                const std::size_t count = std::min(kChunk, plan.local - first);
                field.compute(*plan.set, first, count, chunk.data());
                std::transform(chunk.begin(), chunk.begin() + static_cast<std::ptrdiff_t>(count * c),
                               converted.begin() + static_cast<std::ptrdiff_t>(first * c), narrow_to_float);
              }
            });
            write(field.spec.name, file_float, H5T_NATIVE_FLOAT, sizeof(float), converted.data(), components);
          } else {
            std::vector<double> values;
            run_collective(comm, [&] {
              values.resize(plan.local * c);
              if (plan.local > 0) field.compute(*plan.set, 0, plan.local, values.data());
            });
            write(field.spec.name, file_float, H5T_NATIVE_DOUBLE, sizeof(double), values.data(), components);
          }
          species_record.datasets.push_back({field.spec.name, field.spec.components, float_bytes});
        }
        write("id", H5T_STD_U64LE, H5T_NATIVE_UINT64, sizeof(std::uint64_t), plan.set->ids().data(), 0);
        species_record.datasets.push_back({"id", 1, 8});
        std::vector<std::int64_t> connectivity;
        run_collective(comm, [&] {
          connectivity.resize(plan.local);
          for (std::size_t i = 0; i < plan.local; ++i) connectivity[i] = static_cast<std::int64_t>(plan.offset + i);
        });
        write("connectivity", H5T_STD_I64LE, H5T_NATIVE_INT64, sizeof(std::int64_t), connectivity.data(), 0);
        if (settings_.write_owner_rank) {
          std::vector<std::int32_t> owner;
          run_collective(comm, [&] { owner.assign(plan.local, static_cast<std::int32_t>(rank)); });
          write("owner_rank", H5T_STD_I32LE, H5T_NATIVE_INT32, sizeof(std::int32_t), owner.data(), 0);
          species_record.datasets.push_back({"owner_rank", 1, 4});
        }
        const herr_t closed = group.close();
        check_collective(comm, closed < 0 ? ctx.prefix() + ": closing group failed" : "");
        record.species.push_back(std::move(species_record));
      }
      transfer.reset();
      const herr_t closed = file.close();
      check_collective(comm, closed < 0 ? ctx.prefix() + ": closing the file failed (disk full?)" : "");
    }
    run_collective(comm, [&] {
      if (rank != 0) return;
      {
        h5::Handle access = h5::file_access(ctx, std::nullopt);
        h5::Handle file = ctx.own(H5Fopen(temporary.c_str(), H5F_ACC_RDWR, access.get()), "reopen for attributes");
        for (const auto& plan : plans) {
          if (plan.total == 0) continue;
          h5::Handle group = ctx.own(H5Gopen2(file.get(), species_name(plan.set->species()), H5P_DEFAULT), "open group");
          h5::write_attribute(ctx, group.get(), "count", plan.total);
          for (FieldId f : plan.fields) {
            const FieldSpec& spec = plan.set->fields().spec(f);
            h5::Handle dataset = ctx.own(H5Dopen2(group.get(), spec.name.c_str(), H5P_DEFAULT), "open dataset");
            h5::write_attribute(ctx, dataset.get(), "unit", spec.unit);
            h5::write_attribute(ctx, dataset.get(), "description", spec.description);
          }
          for (ComputedFieldId f : plan.computed) {
            const FieldSpec& spec = plan.set->fields().computed(f).spec;
            h5::Handle dataset = ctx.own(H5Dopen2(group.get(), spec.name.c_str(), H5P_DEFAULT), "open dataset");
            h5::write_attribute(ctx, dataset.get(), "unit", spec.unit);
            h5::write_attribute(ctx, dataset.get(), "description", spec.description);
          }
        }
        h5::write_attribute(ctx, file.get(), "time", time);
        h5::write_attribute(ctx, file.get(), "step", step);
        h5::write_attribute(ctx, file.get(), "frame_index", static_cast<std::int64_t>(frame_index));
        h5::write_attribute(ctx, file.get(), "format", std::string(kFrameFormat));
        ctx.check(file.close(), "close after writing attributes");
      }
    });
  });

  run_collective(comm, [&] {
    if (rank != 0) return;
    if (!scanned_) {
      scan_existing_frames();
      scanned_ = true;
    }
    // Frames at or after this index belong to an earlier run (a restart): this run rewrites them.
    std::erase_if(frames_, [&](const FrameRecord& f) { return f.index >= frame_index; });
    frames_.push_back(std::move(record));
    h5::replace_file_atomically((fs::path(directory_) / kXdmfName).string(), xdmf_text(), false);
  });
}

}  // namespace tfsph
