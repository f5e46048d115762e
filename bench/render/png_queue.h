#ifndef EODBENCH_BENCH_RENDER_PNG_QUEUE_H_
#define EODBENCH_BENCH_RENDER_PNG_QUEUE_H_

#include <condition_variable>
#include <cstddef>
#include <deque>
#include <exception>
#include <filesystem>
#include <mutex>
#include <thread>
#include <utility>

#include "bench/render/image.h"

namespace eodbench {

// Encodes and writes PNGs (WritePng: atomic, fsync'ed) on one background thread, so that
// the GL thread can draw the next frame meanwhile: the write is ~15 ms of a ~60 ms frame,
// mostly fsync. At most `capacity` images wait; Push blocks beyond that.
class PngQueue {
 public:
  explicit PngQueue(size_t capacity = 4);
  // Waits for the queue to drain; errors not collected by Finish are dropped.
  ~PngQueue();
  PngQueue(const PngQueue&) = delete;
  PngQueue& operator=(const PngQueue&) = delete;

  // @throws the first write error of an earlier image (and writes nothing more after one).
  void Push(std::filesystem::path path, Image image);
  // Waits until everything pushed is on disk. @throws the first write error.
  void Finish();

 private:
  void Work();
  void RethrowLocked();

  size_t capacity_;
  std::mutex mutex_;
  std::condition_variable changed_;
  std::deque<std::pair<std::filesystem::path, Image>> pending_;
  size_t in_flight_ = 0;  // taken by the worker, not yet written
  bool stopping_ = false;
  std::exception_ptr error_;
  std::thread worker_;  // last: started once everything above exists
};

}  // namespace eodbench

#endif  // EODBENCH_BENCH_RENDER_PNG_QUEUE_H_
