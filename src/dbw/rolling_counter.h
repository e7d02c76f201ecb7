// COUNTER / COMPLEMENT of GLOBAL_CMD and COMPONENT_RPT (shared/dbw/PACMOD3-SUBSET.md, rules 19-21):
// COUNTER starts at 0, rises by 1 per frame and wraps 15 -> 0; COMPLEMENT is ~COUNTER & 0xF.
//
// The sheet leaves open whether a skipped count is invalid ([GAP] in rule 21). We count it invalid: the
// enable rule asks for "3 consecutive" valid frames, and a skip means a frame was lost or replayed, which
// is exactly what the check is there to catch. The first frame seen (or the first after Reset) may carry
// any counter.
#pragma once

#include <cstdint>

namespace autopath::dbw {

inline std::uint8_t ComplementOf(std::uint8_t counter) { return static_cast<std::uint8_t>(~counter & 0xF); }

// The sender's side: 0, 1, ..., 15, 0, ...
class RollingCounter {
 public:
  std::uint8_t Next() {
    const std::uint8_t c = next_;
    next_ = static_cast<std::uint8_t>((next_ + 1) & 0xF);
    return c;
  }
  void Reset() { next_ = 0; }

 private:
  std::uint8_t next_ = 0;
};

// The receiver's side: validates each frame and counts consecutive valid ones.
class CounterCheck {
 public:
  enum class Result { kValid, kBadComplement, kSkippedCount };

  Result Check(std::uint8_t counter, std::uint8_t complement) {
    Result r = Result::kValid;
    if (complement != ComplementOf(counter)) {
      r = Result::kBadComplement;
    } else if (has_last_ && counter != ((last_ + 1) & 0xF)) {
      r = Result::kSkippedCount;
    }
    has_last_ = true;
    last_ = counter;
    consecutive_valid_ = r == Result::kValid ? consecutive_valid_ + 1 : 0;
    return r;
  }
  int consecutive_valid() const { return consecutive_valid_; }
  void Reset() { *this = CounterCheck(); }

 private:
  bool has_last_ = false;
  std::uint8_t last_ = 0;
  int consecutive_valid_ = 0;
};

}  // namespace autopath::dbw
