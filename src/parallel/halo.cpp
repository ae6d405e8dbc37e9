#include "parallel/halo.hpp"

#include "core/error.hpp"
#include "core/log.hpp"

namespace tfsph {

namespace {
constexpr int kTagIds = 11, kTagFields = 12;
}

size_t HaloPlan::copies_sent() const {
  size_t n = 0;
  for (const auto& s : send_index_) n += s.size();
  return n;
}

void HaloPlan::build(const Decomposition& decomposition, ParticleSet& particles, FieldId position, double width) {
  ScopedEvent event("HaloBuild");
  comm_ = decomposition.comm();
  const int me = decomposition.rank(), size = decomposition.size();
  particles.drop_ghosts();
  const double* x = particles.data(position);
  std::vector<std::vector<std::uint32_t>> per_rank(static_cast<size_t>(size));
  std::vector<int> touched;
  for (size_t i = 0; i < particles.n_owned(); ++i) {
    Box box{{x[3 * i] - width, x[3 * i + 1] - width, x[3 * i + 2] - width},
            {x[3 * i] + width, x[3 * i + 1] + width, x[3 * i + 2] + width}};
    decomposition.ranks_touching(box, touched);
    for (int r : touched)
      if (r != me) per_rank[static_cast<size_t>(r)].push_back(static_cast<std::uint32_t>(i));
  }
  std::vector<int> send_counts(static_cast<size_t>(size)), recv_counts(static_cast<size_t>(size));
  for (int r = 0; r < size; ++r) send_counts[static_cast<size_t>(r)] = static_cast<int>(per_rank[static_cast<size_t>(r)].size());
  check_mpi(MPI_Alltoall(send_counts.data(), 1, MPI_INT, recv_counts.data(), 1, MPI_INT, comm_), "MPI_Alltoall");

  send_ranks_.clear();
  send_index_.clear();
  recv_ranks_.clear();
  recv_offset_.clear();
  recv_count_.clear();
  recv_total_ = 0;
  for (int r = 0; r < size; ++r) {
    if (send_counts[static_cast<size_t>(r)] > 0) {
      send_ranks_.push_back(r);
      send_index_.push_back(std::move(per_rank[static_cast<size_t>(r)]));
    }
    if (recv_counts[static_cast<size_t>(r)] > 0) {
      recv_ranks_.push_back(r);
      recv_offset_.push_back(recv_total_);
      recv_count_.push_back(static_cast<size_t>(recv_counts[static_cast<size_t>(r)]));
      recv_total_ += static_cast<size_t>(recv_counts[static_cast<size_t>(r)]);
    }
  }
  particles.resize_ghosts(recv_total_);

  // Ghost ids.
  std::vector<MPI_Request> requests;
  std::vector<std::vector<std::uint64_t>> id_buffers(send_ranks_.size());
  auto ids = particles.ids();
  const size_t n_owned = particles.n_owned();
  for (size_t k = 0; k < recv_ranks_.size(); ++k) {
    requests.emplace_back();
    MPI_Irecv(ids.data() + n_owned + recv_offset_[k], static_cast<int>(recv_count_[k]), MPI_UINT64_T, recv_ranks_[k],
              kTagIds, comm_, &requests.back());
  }
  for (size_t k = 0; k < send_ranks_.size(); ++k) {
    for (std::uint32_t i : send_index_[k]) id_buffers[k].push_back(ids[i]);
    requests.emplace_back();
    MPI_Isend(id_buffers[k].data(), static_cast<int>(id_buffers[k].size()), MPI_UINT64_T, send_ranks_[k], kTagIds, comm_,
              &requests.back());
  }
  check_mpi(MPI_Waitall(static_cast<int>(requests.size()), requests.data(), MPI_STATUSES_IGNORE), "MPI_Waitall");
  const FieldId fields[] = {position};
  forward(particles, fields);
}

void HaloPlan::forward(ParticleSet& particles, std::span<const FieldId> fields) {
  if (fields.empty() || comm_ == MPI_COMM_NULL) return;
  ScopedEvent event("GhostForward");
  int width = 0;
  for (FieldId f : fields) width += particles.fields().spec(f).components;
  size_t send_total = copies_sent();
  send_buffer_.resize(send_total * static_cast<size_t>(width));
  recv_buffer_.resize(recv_total_ * static_cast<size_t>(width));
  std::vector<MPI_Request> requests;
  requests.reserve(send_ranks_.size() + recv_ranks_.size());
  for (size_t k = 0; k < recv_ranks_.size(); ++k) {
    requests.emplace_back();
    MPI_Irecv(recv_buffer_.data() + recv_offset_[k] * static_cast<size_t>(width), static_cast<int>(recv_count_[k]) * width,
              MPI_DOUBLE, recv_ranks_[k], kTagFields, comm_, &requests.back());
  }
  size_t cursor = 0;
  for (size_t k = 0; k < send_ranks_.size(); ++k) {
    const size_t start = cursor;
    for (std::uint32_t i : send_index_[k])
      for (FieldId f : fields) {
        const int c = particles.fields().spec(f).components;
        const double* d = particles.data(f) + static_cast<size_t>(c) * i;
        for (int j = 0; j < c; ++j) send_buffer_[cursor++] = d[j];
      }
    requests.emplace_back();
    MPI_Isend(send_buffer_.data() + start, static_cast<int>(cursor - start), MPI_DOUBLE, send_ranks_[k], kTagFields, comm_,
              &requests.back());
  }
  check_mpi(MPI_Waitall(static_cast<int>(requests.size()), requests.data(), MPI_STATUSES_IGNORE), "MPI_Waitall");
  const size_t n_owned = particles.n_owned();
  size_t read = 0;
  for (size_t g = 0; g < recv_total_; ++g)
    for (FieldId f : fields) {
      const int c = particles.fields().spec(f).components;
      double* d = particles.data(f) + static_cast<size_t>(c) * (n_owned + g);
      for (int j = 0; j < c; ++j) d[j] = recv_buffer_[read++];
    }
  bytes_forwarded_ += static_cast<std::uint64_t>(cursor) * sizeof(double);
}

}  // namespace tfsph
