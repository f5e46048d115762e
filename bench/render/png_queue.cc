#include "bench/render/png_queue.h"

namespace eodbench {

PngQueue::PngQueue(size_t capacity)
    : capacity_(capacity == 0 ? 1 : capacity), worker_([this] { Work(); }) {}

PngQueue::~PngQueue() {
  {
    std::unique_lock lock(mutex_);
    stopping_ = true;
  }
  changed_.notify_all();
  worker_.join();
}

void PngQueue::RethrowLocked() {
  if (error_) {
    std::exception_ptr error = error_;
    pending_.clear();
    std::rethrow_exception(error);
  }
}

void PngQueue::Push(std::filesystem::path path, Image image) {
  std::unique_lock lock(mutex_);
  changed_.wait(lock, [this] { return pending_.size() < capacity_ || error_; });
  RethrowLocked();
  pending_.emplace_back(std::move(path), std::move(image));
  lock.unlock();
  changed_.notify_all();
}

void PngQueue::Finish() {
  std::unique_lock lock(mutex_);
  changed_.wait(lock, [this] { return (pending_.empty() && in_flight_ == 0) || error_; });
  RethrowLocked();
}

void PngQueue::Work() {
  std::unique_lock lock(mutex_);
  for (;;) {
    changed_.wait(lock, [this] { return !pending_.empty() || stopping_; });
    if (pending_.empty()) return;  // stopping, and everything written
    auto [path, image] = std::move(pending_.front());
    pending_.pop_front();
    ++in_flight_;
    lock.unlock();
    changed_.notify_all();
    std::exception_ptr error;
    try {
      WritePng(path, image);
    } catch (...) {
      error = std::current_exception();
    }
    lock.lock();
    --in_flight_;
    if (error && !error_) error_ = error;
    if (error_) pending_.clear();
    changed_.notify_all();
  }
}

}  // namespace eodbench
