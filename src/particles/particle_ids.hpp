#pragma once
// Global particle ids (docs/architecture.md "Particle ids"). Bits 63..62 of a uint64 id are its
// kind, so ids made by different rules never collide:
//   00  initial film particles, numbered by the scene (ids < 2^62)
//   01  bulk particles, from kFirstBulkId = 2^62 on
//   10  reseeded film particles: (1 << 63) | (step << 28) | rim_id, rim_id < 2^28, step < 2^34
//   11  reserved for future derived ids
#include <cstdint>

namespace tfsph::particle_ids {

inline constexpr int kKindShift = 62;
inline constexpr std::uint64_t kKindMask = std::uint64_t{3} << kKindShift;
inline constexpr std::uint64_t kInitialFilmKind = std::uint64_t{0} << kKindShift;
inline constexpr std::uint64_t kBulkKind = std::uint64_t{1} << kKindShift;
inline constexpr std::uint64_t kReseededFilmKind = std::uint64_t{2} << kKindShift;
inline constexpr std::uint64_t kReservedKind = std::uint64_t{3} << kKindShift;
inline constexpr std::uint64_t kFirstBulkId = kBulkKind;

// Reseeded ids: rim id in bits 0..27, step in bits 28..61.
inline constexpr int kReseedRimBits = 28;
inline constexpr int kReseedStepBits = kKindShift - kReseedRimBits;  // 34
inline constexpr std::uint64_t kReseedRimLimit = std::uint64_t{1} << kReseedRimBits;
inline constexpr std::uint64_t kReseedStepLimit = std::uint64_t{1} << kReseedStepBits;

inline constexpr std::uint64_t kind_of(std::uint64_t id) { return id & kKindMask; }

}  // namespace tfsph::particle_ids
