#include "hydrofrac/coupler/progress_meter.hpp"

namespace hydrofrac::coupler {

void ProgressMeter::update(std::uint64_t steps_done, double time_s) {
  if (out_ == nullptr) return;
  const auto now = Clock::now();
  const bool last = steps_done >= total_;
  if (!last && std::chrono::duration<double>(now - last_).count() < interval_s_) return;
  last_ = now;
  const double elapsed = elapsed_s();
  const double share = total_ ? static_cast<double>(steps_done) / static_cast<double>(total_) : 1.0;
  const double left = share > 0 ? elapsed * (1.0 - share) / share : 0.0;
  std::fprintf(out_, "[coupler] step %llu/%llu  t = %.6g s  %5.1f %%  elapsed %.1f s  left ~%.1f s\n",
               static_cast<unsigned long long>(steps_done), static_cast<unsigned long long>(total_), time_s,
               100.0 * share, elapsed, left);
  std::fflush(out_);
}

}  // namespace hydrofrac::coupler
