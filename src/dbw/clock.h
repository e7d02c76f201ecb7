// The time source of the drive-by-wire adapter and of the emulated car, injectable so unit tests run in
// simulated time deterministically.
//
// WallClock: steady time since construction; SleepUntil sleeps (in slices of at most 1 ms while a wake
// predicate is given, so an in-process peer can wake it).
// ManualClock: a small discrete-event clock. Time moves only inside SleepUntil, which runs the registered
// participants' events in time order up to the target (or until the wake predicate holds), so a DbwPlant
// and an emulated car on an in-process bus advance together, event by event, with no thread and no sleep.
#pragma once

#include <chrono>
#include <functional>
#include <vector>

namespace autopath::dbw {

class Clock {
 public:
  virtual ~Clock() = default;
  virtual double Now() const = 0;
  // Returns once Now() >= t_s, or earlier as soon as `wake` (when given) returns true. Returns at once
  // when t_s <= Now().
  virtual void SleepUntil(double t_s, const std::function<bool()>& wake = {}) = 0;
};

class WallClock final : public Clock {
 public:
  WallClock() : start_(std::chrono::steady_clock::now()) {}
  double Now() const override;
  void SleepUntil(double t_s, const std::function<bool()>& wake = {}) override;

 private:
  std::chrono::steady_clock::time_point start_;
};

class ManualClock final : public Clock {
 public:
  // Something that acts at times of its own choosing (the emulated car). RunEvents(now) must move
  // NextEventTime() past `now`, or the clock would spin.
  class Participant {
   public:
    virtual ~Participant() = default;
    virtual double NextEventTime() const = 0;
    virtual void RunEvents(double now) = 0;
  };

  double Now() const override { return now_; }
  void SleepUntil(double t_s, const std::function<bool()>& wake = {}) override;
  // Not owned; must outlive the clock's use.
  void AddParticipant(Participant* p) { participants_.push_back(p); }

 private:
  double now_ = 0.0;
  std::vector<Participant*> participants_;
};

}  // namespace autopath::dbw
