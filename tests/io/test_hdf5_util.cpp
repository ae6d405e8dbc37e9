// The slab I/O helpers: split transfers (kept below 1 GiB per call) give the same file.
#include <hdf5.h>

#include <numeric>
#include <string>
#include <vector>

#include "io/hdf5_util.hpp"
#include "io_test_util.hpp"

namespace tfsph {
namespace {

using test::rank_of;
using test::size_of;

TEST(Hdf5Util, TransferPiecesStayBelowOneGiB) {
  constexpr std::uint64_t kGiB = std::uint64_t{1} << 30;
  EXPECT_EQ(h5::transfer_pieces(0, 24), 1);
  EXPECT_EQ(h5::transfer_pieces(kGiB / 24, 24), 1);
  EXPECT_EQ(h5::transfer_pieces(kGiB / 24 + 1, 24), 2);
  EXPECT_EQ(h5::transfer_pieces(5 * kGiB / 8, 8), 5);
}

// Rows written in several collective calls per rank (forced by claiming a large maximum local
// row count) land at the right global rows, including on a rank with no rows.
TEST(Hdf5Util, SplitCollectiveWriteAndRead) {
  const std::string dir = test::scratch_directory(MPI_COMM_WORLD, "hdf5_util");
  const std::string path = dir + "/split.h5";
  const int rank = rank_of(MPI_COMM_WORLD), size = size_of(MPI_COMM_WORLD);
  const std::uint64_t local = rank == size - 1 && size > 1 ? 0 : 11 + static_cast<std::uint64_t>(rank);
  std::uint64_t offset = 0, total = 0;
  MPI_Exscan(&local, &offset, 1, MPI_UINT64_T, MPI_SUM, MPI_COMM_WORLD);
  if (rank == 0) offset = 0;
  MPI_Allreduce(&local, &total, 1, MPI_UINT64_T, MPI_SUM, MPI_COMM_WORLD);
  std::vector<double> values(local * 3);
  for (std::uint64_t i = 0; i < local * 3; ++i) values[i] = static_cast<double>(offset * 3 + i);
  const h5::Context ctx("test '" + path + "'");
  h5::silence_errors();
  const std::uint64_t claimed_max = 3 * (std::uint64_t{1} << 30) / 24;  // three pieces of 24-byte rows
  ASSERT_EQ(h5::transfer_pieces(claimed_max, 24), 3);
  {
    h5::Handle access = h5::file_access(ctx, MPI_COMM_WORLD);
    h5::Handle transfer = h5::collective_transfer(ctx);
    h5::Handle file = ctx.own(H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, access.get()), "create");
    h5::write_dataset_collective(MPI_COMM_WORLD, ctx, file.get(), "rows", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE,
                                 sizeof(double), values.data(), offset, local, total, claimed_max, 3, transfer.get());
    transfer.reset();
    ASSERT_GE(file.close(), 0);
  }
  if (rank == 0) {
    hid_t file = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
    hid_t dataset = H5Dopen2(file, "rows", H5P_DEFAULT);
    std::vector<double> all(total * 3, -1.0);
    ASSERT_GE(H5Dread(dataset, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, all.data()), 0);
    std::vector<double> expected(total * 3);
    std::iota(expected.begin(), expected.end(), 0.0);
    EXPECT_EQ(all, expected);
    H5Dclose(dataset);
    H5Fclose(file);
  }
  MPI_Barrier(MPI_COMM_WORLD);
}

}  // namespace
}  // namespace tfsph
