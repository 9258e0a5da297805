#include "run/print_sequence.hpp"

#include <numeric>

#include "run/run_config.hpp"
#include "scenario/units.hpp"

namespace ppfc::app {

PrintSequence::PrintSequence(const World& w, PrintStepHook hook) : w_(w) {
  if (!w.region) {
    pieces_.push_back(std::make_unique<PrintPhase>(w, std::move(hook)));
    lengths_.push_back(w.path.total_length());
    return;
  }
  const RegionPlan& r = *w.region;
  const int n = r.pieces();
  for (int i = 0; i < n; ++i) {
    // the run's settings at the piece's speed (the controllers keep copies)
    RunConfig piece = w.config;
    piece.ppfc.ocp.gains.pd_dot = from_mm(r.speeds[i]);
    piece.clik.pd_dot = from_mm(r.speeds[i]);
    const Eigen::Matrix3Xd achievable =
        w.achievable_tool_path.middleCols(r.first_point[i], r.paths[i].size());
    pieces_.push_back(std::make_unique<PrintPhase>(w.model, piece, r.paths[i], achievable, hook));
    lengths_.push_back(r.paths[i].total_length());
    if (i + 1 < n) {
      travel_.push_back(
          std::make_unique<TravelPhase>(w.model, w.config, r.paths[i], r.paths[i + 1]));
    }
  }
}

const Eigen::VectorXd& PrintSequence::step(const Eigen::Ref<const Eigen::VectorXd>& q,
                                           const Eigen::Ref<const Eigen::VectorXd>& qd,
                                           const SensorReading& reading, TraceRow& row) {
  if (travelling_) {
    const Eigen::VectorXd& command = travel_[piece_]->step(q, reading, row);
    row.k_hat = w_.region->first_point[piece_ + 1] - 1;  // the link to the next piece
    row.lambda = 0.0;
    return command;
  }
  const Eigen::VectorXd& command = pieces_[piece_]->step(q, qd, reading, row);
  if (w_.region) row.k_hat += w_.region->first_point[piece_];
  return command;
}

std::optional<Outcome> PrintSequence::outcome(const Eigen::Vector3d& p, double true_gap, double t) {
  if (travelling_) {
    if (travel_[piece_]->arrived()) {
      travelling_ = false;
      ++piece_;
      return std::nullopt;
    }
    if (travel_[piece_]->timed_out(t)) return Outcome::approach_failed;
    return std::nullopt;
  }
  std::optional<Outcome> end = pieces_[piece_]->outcome(p, true_gap);
  if (end && *end == Outcome::completed && piece_ + 1 < pieces_.size()) {
    travelling_ = true;
    return std::nullopt;
  }
  return end;
}

int PrintSequence::solves_not_converged() const {
  int n = 0;
  for (const auto& piece : pieces_) n += piece->solves_not_converged();
  return n;
}

int PrintSequence::layer() const {
  if (!w_.region) return 0;
  const bool next = travelling_ && travel_[piece_]->lifted();
  return w_.region->layer_of_piece(static_cast<int>(piece_) + (next ? 1 : 0));
}

double PrintSequence::progress() const {
  const double total = std::accumulate(lengths_.begin(), lengths_.end(), 0.0);
  double done = std::accumulate(lengths_.begin(), lengths_.begin() + piece_, 0.0);
  if (!travelling_)
    done += pieces_[piece_]->progress() * lengths_[piece_];
  else
    done += lengths_[piece_];
  return total > 0.0 ? done / total : 0.0;
}

}  // namespace ppfc::app
