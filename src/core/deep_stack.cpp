#include "core/deep_stack.h"

#include <pthread.h>

#include <exception>

namespace jz {

namespace {

struct Job {
  const std::function<void()>* fn = nullptr;
  std::exception_ptr error;
};

void* runJob(void* arg) {
  Job& job = *static_cast<Job*>(arg);
  try {
    (*job.fn)();
  } catch (...) {
    job.error = std::current_exception();
  }
  return nullptr;
}

}  // namespace

void runWithStack(std::size_t bytes, const std::function<void()>& fn) {
  Job job;
  job.fn = &fn;
  pthread_attr_t attr;
  bool started = false;
  pthread_t thread{};
  if (pthread_attr_init(&attr) == 0) {
    if (pthread_attr_setstacksize(&attr, bytes) == 0) started = pthread_create(&thread, &attr, runJob, &job) == 0;
    pthread_attr_destroy(&attr);
  }
  if (!started) {
    fn();  // no thread to be had: the caller's stack, as before
    return;
  }
  pthread_join(thread, nullptr);
  if (job.error) std::rethrow_exception(job.error);
}

}  // namespace jz
