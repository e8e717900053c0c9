#pragma once
// Scratch shared by stages that never run at once (an overlay): each stage's working arrays are
// live only inside one of its calls, so the topology places them in one region and every stage
// claims it for the length of a call. A claim while another stage holds it is a programmer error
// (two stages' arrays would be the same bytes), caught as a fatal assertion.
#include <cstdint>

#include "platform/assert.hpp"

namespace rovernav::platform {

//! Who holds a shared scratch region; static in the topology, one per region.
class ScratchOwner {
 public:
  //! Takes the region for `holder` (a stage's name, for the fatal record).
  void claim(const char* holder) {
    RN_ASSERT(holder != nullptr);
    RN_ASSERT(holder_ == nullptr);  // another stage's arrays are live in the region
    holder_ = holder;
    ++claims_;
  }
  //! Gives the region back; `holder` holds it.
  void release(const char* holder) {
    RN_ASSERT(holder_ == holder);
    holder_ = nullptr;
  }
  //! The stage holding the region, or null.
  const char* holder() const { return holder_; }
  //! Claims since boot.
  std::uint32_t claims() const { return claims_; }

 private:
  const char* holder_ = nullptr;
  std::uint32_t claims_ = 0;
};

//! Holds a region for one scope: claims on construction, releases on destruction.
class ScratchClaim {
 public:
  ScratchClaim(ScratchOwner* owner, const char* holder) : owner_(owner), holder_(holder) {
    RN_ASSERT(owner_ != nullptr);
    owner_->claim(holder_);
  }
  ~ScratchClaim() { owner_->release(holder_); }
  ScratchClaim(const ScratchClaim&) = delete;
  ScratchClaim& operator=(const ScratchClaim&) = delete;

 private:
  ScratchOwner* owner_;
  const char* holder_;
};

}  // namespace rovernav::platform
