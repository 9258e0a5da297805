#include "metrics/metrics.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "metrics/path_progress.hpp"
#include "metrics/registration.hpp"

namespace ppfc::app {

SampleStats sample_stats(std::vector<double> v) {
  SampleStats s;
  s.count = static_cast<int>(v.size());
  if (v.empty()) return s;
  double sum = 0, sum_sq = 0;
  for (double x : v) {
    sum += x;
    sum_sq += x * x;
  }
  s.mean = sum / v.size();
  s.rms = std::sqrt(sum_sq / v.size());
  double var = 0;
  for (double x : v) var += (x - s.mean) * (x - s.mean);
  s.std = std::sqrt(var / v.size());
  std::sort(v.begin(), v.end());
  s.min = v.front();
  s.max = v.back();
  // linear interpolation between the closest ranks
  const auto percentile = [&](double q) {
    const double pos = q * (v.size() - 1);
    const size_t lo = static_cast<size_t>(pos), hi = std::min(lo + 1, v.size() - 1);
    return v[lo] + (pos - lo) * (v[hi] - v[lo]);
  };
  s.p5 = percentile(0.05);
  s.p50 = percentile(0.5);
  s.p95 = percentile(0.95);
  s.p99 = percentile(0.99);
  return s;
}

Eigen::Matrix3Xd desired_tool_path(const Path& path, double target_height) {
  return path.points() - target_height * path.normals();
}

namespace {

// the printing rows' samples, and the counts over every row
struct TraceSamples {
  std::vector<Eigen::Vector3d> printed;
  std::vector<double> printed_t, angles_deg, gaps_mm, solves_ms, feedbacks_ms;
  int solver_failures = 0, qp_limit_steps = 0;
  std::vector<PrintedSample> samples;  // the printing rows', as far as the trace gives them
};

// Algorithm 1's place along the path, m: the arc to (k, lambda), lambda clamped to the segment
double arc_to(const Path& path, int k, double lambda) {
  k = std::clamp(k, 0, path.last_segment());
  return path.arc_length(k) + std::clamp(lambda, 0.0, path.length(k));
}

TraceSamples trace_samples(const std::vector<TraceRow>& trace, const Path& path,
                           double target_height) {
  TraceSamples out;
  for (std::size_t i = 0; i < trace.size(); ++i) {
    const TraceRow& r = trace[i];
    if (r.solve_us > 0) out.solves_ms.push_back(r.solve_us * 1e-3);
    if (r.solve_us > 0) out.feedbacks_ms.push_back(r.feedback_us * 1e-3);
    out.qp_limit_steps += r.status.has(kQpLimit);
    if (r.status.kind == StepKind::fallback || r.status.kind == StepKind::stopped) {
      ++out.solver_failures;
    }
    if (!r.extruding) continue;
    out.printed.push_back(r.p);
    out.printed_t.push_back(r.t);
    const Eigen::Vector3d nd = path.interpolated_normal(r.k_hat, r.lambda);
    out.angles_deg.push_back(std::acos(std::clamp(r.n.dot(nd), -1.0, 1.0)) * 180.0 / M_PI);
    const double gap_mm = (r.h_true - target_height) * 1e3;
    if (std::isfinite(r.h_true)) out.gaps_mm.push_back(gap_mm);
    PrintedSample sample;
    sample.row = i;
    sample.t = r.t;
    sample.tracked = r.p;
    sample.path_arc_mm = arc_to(path, r.k_hat, r.lambda) * 1e3;
    sample.angle_deg = out.angles_deg.back();
    sample.layer_error_mm = std::isfinite(r.h_true) ? gap_mm : std::nan("");
    out.samples.push_back(sample);
  }
  return out;
}

SampleStats stats_in_mm(const std::vector<double>& metres) {
  std::vector<double> mm(metres.size());
  for (size_t i = 0; i < mm.size(); ++i) mm[i] = metres[i] * 1e3;
  return sample_stats(mm);
}

// Table II: ICP of the printed points onto the desired tool path (Section V)
void position_metrics(const Eigen::Matrix3Xd& printed, const PolylineDistance& desired,
                      RunMetrics& out, std::vector<PrintedSample>& samples) {
  const Registration reg = register_printed_path(printed, desired);
  for (std::size_t i = 0; i < samples.size(); ++i) {
    samples[i].registered = reg.registered.col(static_cast<Eigen::Index>(i));
    samples[i].position_mm = reg.distances[i] * 1e3;
  }
  const SampleStats s = stats_in_mm(reg.distances);
  out.position_rms_mm = s.rms;
  out.position_std_mm = s.std;
  out.position_max_mm = s.max;
  out.icp_iterations = reg.iterations;
  out.registration = reg.desired_to_printed.matrix();
}

// the printed points against the achievable path: tracking, speed, coverage
void tracking_metrics(const Eigen::Matrix3Xd& printed, const std::vector<double>& t,
                      const Eigen::Matrix3Xd& achievable, RunMetrics& out,
                      std::vector<PrintedSample>& samples) {
  const PolylineDistance reachable(achievable);
  std::vector<double> off(static_cast<size_t>(printed.cols()));
  for (size_t i = 0; i < off.size(); ++i) off[i] = reachable.closest(printed.col(i)).distance;
  const PathProgress progress = path_progress(t, printed, achievable);
  const bool placed = progress.arc.size() == samples.size();
  for (size_t i = 0, speed = 0; i < samples.size(); ++i) {
    samples[i].tracked = printed.col(static_cast<Eigen::Index>(i));
    samples[i].tracking_mm = off[i] * 1e3;
    if (!placed) continue;
    samples[i].arc_mm = progress.arc[i] * 1e3;
    // path_progress gives a speed for each step forward in time
    const bool later = i > 0 && t[i] > t[i - 1];
    samples[i].speed_mm_s = later ? progress.speed[speed++] * 1e3 : std::nan("");
  }
  const SampleStats d = stats_in_mm(off);
  out.tracking_rms_mm = d.rms;
  out.tracking_std_mm = d.std;
  out.tracking_max_mm = d.max;

  const SampleStats v = stats_in_mm(progress.speed);
  out.speed_along_path_p5_mm_s = v.p5;
  out.speed_along_path_p50_mm_s = v.p50;
  out.speed_along_path_p95_mm_s = v.p95;
  out.speed_along_path_max_mm_s = v.max;
  out.speed_along_path_min_mm_s = v.min;
  out.backtrack_mm = progress.backtrack * 1e3;
  out.path_coverage = progress.coverage;
  out.path_completion = progress.completion;
}

}  // namespace

void compute_error_metrics(const std::vector<TraceRow>& trace, const Path& path,
                           double target_height, RunMetrics& out,
                           const Eigen::Matrix3Xd* achievable,
                           const std::vector<Eigen::Vector3d>* printed_at_rest,
                           std::vector<PrintedSample>* printed_samples) {
  TraceSamples samples = trace_samples(trace, path, target_height);
  out.solver_failures = samples.solver_failures;
  out.qp_limit_steps = samples.qp_limit_steps;
  out.printed_points = static_cast<int>(samples.printed.size());
  const PolylineDistance desired(desired_tool_path(path, target_height));
  if (samples.printed.size() >= 3) {
    Eigen::Matrix3Xd p(3, static_cast<Eigen::Index>(samples.printed.size()));
    for (size_t i = 0; i < samples.printed.size(); ++i) p.col(i) = samples.printed[i];
    position_metrics(p, desired, out, samples.samples);
    if (achievable != nullptr) {
      Eigen::Matrix3Xd rest = p;
      if (printed_at_rest != nullptr && printed_at_rest->size() == samples.printed.size()) {
        for (size_t i = 0; i < printed_at_rest->size(); ++i) rest.col(i) = (*printed_at_rest)[i];
      }
      tracking_metrics(rest, samples.printed_t, *achievable, out, samples.samples);
    }
  }
  // the floor: what a perfect controller would score on the same measure
  if (achievable != nullptr && achievable->cols() >= 3) {
    const SampleStats f = stats_in_mm(register_printed_path(*achievable, desired).distances);
    out.position_floor_rms_mm = f.rms;
    out.position_floor_max_mm = f.max;
  }
  const SampleStats a = sample_stats(samples.angles_deg);
  out.angle_rms_deg = a.rms;
  out.angle_std_deg = a.std;
  out.angle_max_deg = a.max;
  out.layer_height_rms_error_mm = sample_stats(samples.gaps_mm).rms;
  out.layer_height_max_error_mm = 0;
  std::vector<double> gap_errors_mm(samples.gaps_mm.size());
  for (std::size_t i = 0; i < gap_errors_mm.size(); ++i) {
    gap_errors_mm[i] = std::abs(samples.gaps_mm[i]);
    out.layer_height_max_error_mm = std::max(out.layer_height_max_error_mm, gap_errors_mm[i]);
  }
  out.layer_height_p95_error_mm = sample_stats(gap_errors_mm).p95;
  const SampleStats t = sample_stats(samples.solves_ms);
  out.solve_time_mean_ms = t.mean;
  out.solve_time_std_ms = t.std;
  out.solve_time_p99_ms = t.p99;
  out.solve_time_max_ms = t.max;
  const SampleStats f = sample_stats(samples.feedbacks_ms);
  out.feedback_time_mean_ms = f.mean;
  out.feedback_time_p99_ms = f.p99;
  out.feedback_time_max_ms = f.max;
  if (printed_samples != nullptr) *printed_samples = std::move(samples.samples);
}

std::string truth_text(const RunMetrics& m) {
  char text[256];
  std::snprintf(text, sizeof text,
                "what the skin got: bead placement rms %.3f mm (max %.3f), on target %.1f %%, "
                "true gap error rms %.3f mm (max %.3f), true angle rms %.3f deg (max %.3f)",
                m.bead_placement_rms_mm, m.bead_placement_max_mm, 100 * m.bead_on_target,
                m.true_gap_rms_error_mm, m.true_gap_max_error_mm, m.true_angle_rms_deg,
                m.true_angle_max_deg);
  return text;
}

std::string step_timing_text(const RunMetrics& m) {
  char text[256];
  std::snprintf(text, sizeof text,
                "per control step: %.1f us = solver %.1f, controllers %.1f, physics %.1f, "
                "sensor %.1f, recorder %.1f, after the loop %.1f",
                m.timing_step_us, m.timing_solver_us, m.timing_controller_us, m.timing_physics_us,
                m.timing_sensor_us, m.timing_record_us, m.timing_post_us);
  return text;
}

}  // namespace ppfc::app
