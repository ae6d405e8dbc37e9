#include "parallel/migration.hpp"

#include <cstring>
#include <string>
#include <vector>

#include "core/error.hpp"
#include "core/log.hpp"

namespace tfsph {

std::uint64_t global_count(MPI_Comm comm, const ParticleSet& particles) {
  std::uint64_t n = particles.n_owned(), total = 0;
  MPI_Allreduce(&n, &total, 1, MPI_UINT64_T, MPI_SUM, comm);
  return total;
}

size_t migrate(const Decomposition& decomposition, ParticleSet& particles, FieldId position) {
  ScopedEvent event("Migrate");
  MPI_Comm comm = decomposition.comm();
  const int me = decomposition.rank(), size = decomposition.size();
  particles.drop_ghosts();
  const std::uint64_t count_before = global_count(comm, particles);

  const std::vector<FieldId> moved_fields = particles.fields().with(kMigrated);
  int width = 1;  // the id travels as the first value, bit-copied into a double slot
  for (FieldId f : moved_fields) width += particles.fields().spec(f).components;

  std::vector<std::vector<double>> outgoing(static_cast<size_t>(size));
  std::vector<char> keep(particles.n_owned(), 1);
  size_t sent = 0;
  const double* x = particles.data(position);
  auto ids = particles.ids();
  for (size_t i = 0; i < particles.n_owned(); ++i) {
    int owner = decomposition.owner(x + 3 * i);
    if (owner == me) continue;
    keep[i] = 0;
    ++sent;
    auto& out = outgoing[static_cast<size_t>(owner)];
    double id_bits;
    static_assert(sizeof(double) == sizeof(std::uint64_t));
    std::memcpy(&id_bits, &ids[i], sizeof(double));
    out.push_back(id_bits);
    for (FieldId f : moved_fields) {
      const int c = particles.fields().spec(f).components;
      const double* d = particles.data(f) + static_cast<size_t>(c) * i;
      out.insert(out.end(), d, d + c);
    }
  }
  std::uint64_t any_sent = sent, total_sent = 0;
  MPI_Allreduce(&any_sent, &total_sent, 1, MPI_UINT64_T, MPI_SUM, comm);
  if (total_sent == 0) return 0;  // nothing moves anywhere: skip the exchange

  std::vector<int> send_counts(static_cast<size_t>(size)), recv_counts(static_cast<size_t>(size));
  for (int r = 0; r < size; ++r) send_counts[static_cast<size_t>(r)] = static_cast<int>(outgoing[static_cast<size_t>(r)].size());
  check_mpi(MPI_Alltoall(send_counts.data(), 1, MPI_INT, recv_counts.data(), 1, MPI_INT, comm), "MPI_Alltoall");
  std::vector<std::vector<double>> incoming(static_cast<size_t>(size));
  std::vector<MPI_Request> requests;
  for (int r = 0; r < size; ++r) {
    if (recv_counts[static_cast<size_t>(r)] > 0) {
      incoming[static_cast<size_t>(r)].resize(static_cast<size_t>(recv_counts[static_cast<size_t>(r)]));
      requests.emplace_back();
      MPI_Irecv(incoming[static_cast<size_t>(r)].data(), recv_counts[static_cast<size_t>(r)], MPI_DOUBLE, r, 21, comm,
                &requests.back());
    }
    if (send_counts[static_cast<size_t>(r)] > 0) {
      requests.emplace_back();
      MPI_Isend(outgoing[static_cast<size_t>(r)].data(), send_counts[static_cast<size_t>(r)], MPI_DOUBLE, r, 21, comm,
                &requests.back());
    }
  }
  check_mpi(MPI_Waitall(static_cast<int>(requests.size()), requests.data(), MPI_STATUSES_IGNORE), "MPI_Waitall");

  particles.compact_owned(keep);
  size_t arrivals = 0;
  for (const auto& in : incoming) arrivals += in.size() / static_cast<size_t>(width);
  size_t next = particles.n_owned();
  particles.resize_owned(next + arrivals);
  auto new_ids = particles.ids();
  for (const auto& in : incoming) {
    for (size_t p = 0; p + static_cast<size_t>(width) <= in.size(); p += static_cast<size_t>(width), ++next) {
      std::memcpy(&new_ids[next], &in[p], sizeof(double));
      size_t read = p + 1;
      for (FieldId f : moved_fields) {
        const int c = particles.fields().spec(f).components;
        double* d = particles.data(f) + static_cast<size_t>(c) * next;
        for (int j = 0; j < c; ++j) d[j] = in[read++];
      }
    }
  }
  const std::uint64_t count_after = global_count(comm, particles);
  if (count_after != count_before)
    throw Error("migration lost or duplicated particles of species '" + std::string(species_name(particles.species())) +
                "': " + std::to_string(count_before) + " before, " + std::to_string(count_after) + " after");
  return sent;
}

}  // namespace tfsph
