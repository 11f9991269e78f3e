#include "boundary/parallel_points.h"

#include <omp.h>

#include <exception>

namespace tumbledock::boundary {

std::vector<std::string> RunTasks(long n, int threads, const std::function<void(long)>& task,
                                  const std::function<void(long)>& done) {
  std::vector<std::string> errors(static_cast<std::size_t>(n > 0 ? n : 0));
  long finished = 0;
#pragma omp parallel for schedule(dynamic, 1) num_threads(threads > 0 ? threads : 1)
  for (long i = 0; i < n; ++i) {
    try {
      task(i);
    } catch (const std::exception& e) {
      const std::string what = e.what();
      errors[static_cast<std::size_t>(i)] = what.empty() ? "exception without a message" : what;
    } catch (...) {
      errors[static_cast<std::size_t>(i)] = "unknown exception";
    }
#pragma omp critical(tumbledock_boundary_progress)
    {
      ++finished;
      if (done) {
        try {
          done(finished);
        } catch (...) {
        }
      }
    }
  }
  return errors;
}

}  // namespace tumbledock::boundary
