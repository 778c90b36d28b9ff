// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef pxTripleBuffer_h
#define pxTripleBuffer_h

#include <array>
#include <atomic>

namespace parallax
{
/**
 * Lock-free hand-over of the latest value from one producer thread to one consumer thread
 * (e.g. filters designed by a worker, picked up by the audio callback): three slots, the
 * producer fills back(), publish() exchanges it with the middle slot; the consumer's
 * consume() exchanges front() with the middle slot when something new was published. Neither
 * side waits, locks or allocates; values left in slots are reused (their memory too).
 */
template<typename T>
class TripleBuffer
{
public:
  /** The producer's slot: fill it, then publish(). */
  T& back() { return this->Slots[this->Back]; }
  void publish()
  {
    this->Back = this->Middle.exchange(this->Back | Fresh, std::memory_order_acq_rel) & Index;
  }
  /** Whether something new was published since the last consume() (consumer side). */
  bool pending() const { return (this->Middle.load(std::memory_order_acquire) & Fresh) != 0; }
  /** Take the latest published value into front(); false (front() unchanged) if none. */
  bool consume()
  {
    if (!this->pending())
    {
      return false;
    }
    this->Front = this->Middle.exchange(this->Front, std::memory_order_acq_rel) & Index;
    return true;
  }
  /** The consumer's slot. */
  T& front() { return this->Slots[this->Front]; }
  const T& front() const { return this->Slots[this->Front]; }
  /** All slots (to preallocate them before the threads start). */
  std::array<T, 3>& slots() { return this->Slots; }

private:
  static constexpr int Index = 3;
  static constexpr int Fresh = 4;
  std::array<T, 3> Slots{};
  int Back = 0;
  int Front = 1;
  std::atomic<int> Middle{ 2 };
};
} // namespace parallax

#endif
