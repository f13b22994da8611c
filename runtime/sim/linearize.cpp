#include "runtime/sim/linearize.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <numbers>
#include <numeric>

#include <fmt/format.h>

#include "engine/context.hpp"
#include "engine/text.hpp"

namespace fbc {

namespace {

constexpr std::size_t kMaxCoordinates = 5000;     // A is dense: n² doubles (200 MB) and O(n³) for its eigenvalues
constexpr std::int64_t kMaxPeriodTicks = 10'000'000;
constexpr int kStepTries = 10;                     // the step shrinks 8x per try while the slopes disagree

// One real value of the run state: a block's output signal or a part of its state.
struct Coordinate {
  std::string name;
  DataType type = DataType::REAL;
  bool is_signal = true;
  Slot slot;                 // is_signal
  std::size_t block = 0;     // !is_signal: the block and the byte offset in its state
  std::size_t offset = 0;
};

double get(const Context& ctx, const Coordinate& x) {
  if (x.is_signal) return ctx.read(x.slot);
  const std::byte* p = ctx.block_state(x.block) + x.offset;
  if (x.type == DataType::LREAL) {
    double v;
    std::memcpy(&v, p, sizeof v);
    return v;
  }
  float v;
  std::memcpy(&v, p, sizeof v);
  return v;
}

void set(Context& ctx, const Coordinate& x, double value) {
  if (x.is_signal) return ctx.write(x.slot, value);
  std::byte* p = ctx.block_state(x.block) + x.offset;
  if (x.type == DataType::LREAL) {
    std::memcpy(p, &value, sizeof value);
  } else {
    const auto v = static_cast<float>(value);
    std::memcpy(p, &v, sizeof v);
  }
}

bool is_real(DataType t) { return t == DataType::REAL || t == DataType::LREAL; }

std::vector<Coordinate> coordinates(const CompiledChart& c) {
  std::vector<Coordinate> xs;
  for (std::size_t b = 0; b < c.blocks.size(); ++b) {
    const CompiledBlock& blk = c.blocks[b];
    const auto& pins = blk.type->pins;
    for (std::size_t p = 0; p < pins.size(); ++p)
      if (pins[p].dir == PinDir::Out && is_real(pins[p].type))
        xs.push_back({blk.name + "." + std::string(pins[p].name), pins[p].type, true,
                      c.pin_slot(blk, static_cast<int>(p))});
    for (const StateVar& v : blk.type->states) {
      const std::size_t size = v.type == DataType::LREAL ? sizeof(double) : sizeof(float);
      for (std::size_t k = 0; k < v.count; ++k) {
        std::string name = fmt::format("{}[{}]", blk.name, v.name);
        if (v.count > 1) name += fmt::format("[{}]", k);
        xs.push_back({std::move(name), v.type, false, {}, b, v.offset + k * size});
      }
    }
  }
  return xs;
}

// A handle on an input u: a parameter (set_param) or an interface input (write).
struct Input {
  std::string name;
  const ParamInfo* param = nullptr;
  Slot slot;
  DataType type = DataType::REAL;
};

double get(const Context& ctx, const Input& u) { return ctx.read(u.param ? u.param->slot : u.slot); }
void set(Context& ctx, const Input& u, double v) {
  if (u.param) ctx.set_param(*u.param, v);
  else ctx.write(u.slot, v);
}

std::optional<Input> find_input(const CompiledChart& c, const std::string& name, std::string* why) {
  if (const ParamInfo* p = c.find_param(name)) {
    if (p->structural) {
      *why = fmt::format("input '{}' sets a sampling time; choose it with --set {}=... instead", name, name);
      return std::nullopt;
    }
    if (!is_real(p->type)) {
      *why = fmt::format("input '{}' is {}; only REAL or LREAL values can be perturbed", name, type_name(p->type));
      return std::nullopt;
    }
    return Input{name, p, p->slot, p->type};
  }
  for (const SignalInfo& s : c.inputs)
    if (s.name == name) {
      if (!is_real(s.slot.type)) {
        *why = fmt::format("input '{}' is {}; only REAL or LREAL values can be perturbed", name, type_name(s.slot.type));
        return std::nullopt;
      }
      return Input{name, nullptr, s.slot, s.slot.type};
    }
  std::vector<std::string_view> names;
  for (const auto& p : c.params)
    if (!p.structural) names.push_back(p.name);
  for (const auto& s : c.inputs) names.push_back(s.name);
  *why = fmt::format("input '{}' is neither a parameter nor an interface input of chart '{}'{}", name, c.name,
                     did_you_mean(name, names));
  return std::nullopt;
}

// Rounding noise of a value as stored: REAL in float, LREAL in double.
double noise(DataType t, double v) {
  const double eps = t == DataType::REAL ? std::numeric_limits<float>::epsilon()
                                         : std::numeric_limits<double>::epsilon();
  return 8 * eps * std::max(std::abs(v), 1.0);
}

struct Column {
  Eigen::VectorXd slope;
  bool kink = false;
};

// Central differences of the map of one period, x(k+1) = f(x(k), u), around
// the operating point held in a snapshot.
class Differencer {
 public:
  Differencer(Context& ctx, const std::vector<Coordinate>& xs, std::int64_t period_ticks, double rel_step)
      : ctx_(ctx), xs_(xs), n_(static_cast<Eigen::Index>(xs.size())), period_(period_ticks), rel_(rel_step),
        op_(ctx.snapshot()), judged_(xs.size(), true) {
    x0_ = read_all();
    ctx_.run_ticks(period_);
    x1_ = read_all();
    noise_.resize(n_);
    for (Eigen::Index i = 0; i < n_; ++i) noise_[i] = noise(xs_[static_cast<std::size_t>(i)].type, x1_[i]);
    cap_ = rel_ * std::max(x0_.cwiseAbs().maxCoeff(), 1.0);
  }
  ~Differencer() { ctx_.restore(op_); }
  Differencer(const Differencer&) = delete;
  Differencer& operator=(const Differencer&) = delete;

  const Eigen::VectorXd& x0() const { return x0_; }
  Eigen::Index size() const { return n_; }
  // Only these rows are judged from now on: a value nothing reads may be as
  // jagged as it likes (DIV's integer quotient YIN).
  void judge_only(const std::vector<bool>& rows) { judged_ = rows; }

  // One probe at the starting step, for the structure: which rows move at all.
  template <class Put, class Now> Eigen::VectorXd rough(double v0, const Put& put, const Now& now) {
    double h = 0;
    const Probe p = start(v0, h, put, now);
    return p.moved ? p.slope : Eigen::VectorXd::Zero(n_);
  }

  // d x(k+1) / d v for v set through `put` from its value v0. The step starts
  // at rel_step·max(|v0|, 1) and shrinks while the slopes from above and below
  // disagree (a limit, a switch, curvature). Then it grows toward
  // rel_step·(the largest value in the run state) while the slope stays the
  // same: REAL signals are float, and a small value (an error, a torque) that
  // moves a large one (a speed) must move it well above its rounding. Growth
  // stops where the slope changes, which also catches a limit hit on both sides.
  template <class Put, class Now> Column column(double v0, const Put& put, const Now& now) {
    double h = 0;
    Probe p = start(v0, h, put, now);
    Column col;
    if (!p.moved) {  // no representable step: the value is out of reach of any change
      col.slope = Eigen::VectorXd::Zero(n_);
      return col;
    }
    const Probe first = p;
    for (int k = 0; !p.agree && k < kStepTries; ++k) {
      const Probe q = probe(v0, h / 8, put, now);
      if (!q.moved) break;
      h /= 8;
      p = q;
    }
    if (!p.agree) {  // a kink at every scale: the mean of both sides, at the first step
      col.slope = first.slope;
      col.kink = true;
      return col;
    }
    while (h * 8 <= cap_) {
      const Probe q = probe(v0, h * 8, put, now);
      if (!q.agree || !close(q.slope, p.slope, p.h)) break;
      h *= 8;
      p = q;
    }
    col.slope = p.slope;
    return col;
  }

 private:
  struct Probe {
    Eigen::VectorXd slope;
    double h = 0;        // the smaller of the two steps the values actually took
    bool moved = false;  // false: the step is below the value's resolution
    bool agree = false;  // the slopes from above and below agree
  };

  // The first probe, at rel_step·max(|v0|, 1), grown until the value moves at all; h is its step.
  template <class Put, class Now> Probe start(double v0, double& h, const Put& put, const Now& now) {
    h = rel_ * std::max(std::abs(v0), 1.0);
    Probe p = probe(v0, h, put, now);
    for (int k = 0; !p.moved && k < kStepTries; ++k) p = probe(v0, h *= 8, put, now);
    return p;
  }

  Eigen::VectorXd read_all() const {
    Eigen::VectorXd v(n_);
    for (Eigen::Index i = 0; i < n_; ++i) v[i] = get(ctx_, xs_[static_cast<std::size_t>(i)]);
    return v;
  }

  template <class Put, class Now> Probe probe(double v0, double h, const Put& put, const Now& now) {
    Probe p;
    ctx_.restore(op_);
    put(v0 + h);
    const double hp = now() - v0;
    ctx_.run_ticks(period_);
    const Eigen::VectorXd xp = read_all();
    ctx_.restore(op_);
    put(v0 - h);
    const double hm = v0 - now();
    ctx_.run_ticks(period_);
    const Eigen::VectorXd xm = read_all();
    p.moved = hp > 0 && hm > 0;
    if (!p.moved) return p;
    p.h = std::min(hp, hm);
    p.slope = (xp - xm) / (hp + hm);
    p.agree = close((xp - x1_) / hp, (x1_ - xm) / hm, p.h);
    return p;
  }

  // Rows computed in float carry the rounding noise of their operands, which
  // may be far larger than the row's own value (a difference of two speeds):
  // a row is judged against the column's largest slope and that noise too.
  bool close(const Eigen::VectorXd& a, const Eigen::VectorXd& b, double h) const {
    double largest = 0;
    for (Eigen::Index i = 0; i < n_; ++i)
      if (judged_[static_cast<std::size_t>(i)]) largest = std::max({largest, std::abs(a[i]), std::abs(b[i])});
    for (Eigen::Index i = 0; i < n_; ++i)
      if (judged_[static_cast<std::size_t>(i)] &&
          std::abs(a[i] - b[i]) > 5e-3 * (std::abs(a[i]) + std::abs(b[i])) + 1e-3 * largest + 2 * noise_[i] / h)
        return false;
    return true;
  }

  Context& ctx_;
  const std::vector<Coordinate>& xs_;
  Eigen::Index n_;
  std::int64_t period_;
  double rel_;
  Context::Snapshot op_;
  std::vector<bool> judged_;
  Eigen::VectorXd x0_, x1_, noise_;
  double cap_ = 0;
};

// Which coordinates a later period reads. One is dropped when nothing else
// reads it and it is overwritten (its column is zero: a pole at z = 0) or
// merely held (x' = x and nothing moves it: a value a block keeps but does
// not use, such as an ideal encoder's count); dropping one may leave others
// unread in turn. Outputs are kept.
std::vector<bool> read_later(const Eigen::MatrixXd& jac, const std::vector<std::size_t>& outputs) {
  const auto n = static_cast<std::size_t>(jac.rows());
  std::vector<bool> keep(n, true);
  for (bool changed = true; changed;) {
    changed = false;
    for (std::size_t j = 0; j < n; ++j) {
      if (!keep[j] || std::find(outputs.begin(), outputs.end(), j) != outputs.end()) continue;
      const auto jj = static_cast<Eigen::Index>(j);
      bool unread = true, unmoved = true;
      for (std::size_t i = 0; i < n; ++i) {
        if (!keep[i] || i == j) continue;
        const auto ii = static_cast<Eigen::Index>(i);
        unread = unread && jac(ii, jj) == 0.0;
        unmoved = unmoved && jac(jj, ii) == 0.0;
      }
      if (unread && (jac(jj, jj) == 0.0 || (unmoved && jac(jj, jj) == 1.0))) {
        keep[j] = false;
        changed = true;
      }
    }
  }
  return keep;
}

}  // namespace

std::optional<LinearModel> linearize(const std::shared_ptr<const CompiledChart>& chart, const LinearizeOptions& o,
                                     std::string* why) {
  const CompiledChart& c = *chart;
  LinearModel m;
  m.period_ticks = 1;
  for (const auto& g : c.groups) {
    // Checked before it can overflow: std::lcm of large periods wraps (to a negative period).
    const std::int64_t step = g.period_ticks / std::gcd(m.period_ticks, g.period_ticks);
    if (step > kMaxPeriodTicks / m.period_ticks) {
      m.period_ticks = kMaxPeriodTicks + 1;
      break;
    }
    m.period_ticks *= step;
  }
  if (m.period_ticks > kMaxPeriodTicks) {
    *why = fmt::format("the runtime groups' sampling times have a common period of more than {} ticks; give them "
                       "sampling times that are multiples of each other",
                       kMaxPeriodTicks);
    return std::nullopt;
  }
  m.period_s = static_cast<double>(m.period_ticks * c.base_clock_ns) * 1e-9;
  const std::int64_t at = (o.at_ns + c.base_clock_ns - 1) / c.base_clock_ns;
  m.at_tick = (at + m.period_ticks - 1) / m.period_ticks * m.period_ticks;

  std::vector<Input> inputs;
  for (const auto& name : o.inputs) {
    auto u = find_input(c, name, why);
    if (!u) return std::nullopt;
    inputs.push_back(*u);
    m.inputs.push_back(name);
  }
  const std::vector<Coordinate> xs = coordinates(c);
  m.coordinates = xs.size();
  if (xs.empty()) {
    *why = fmt::format("chart '{}' has no REAL or LREAL block outputs or states: nothing to linearise", c.name);
    return std::nullopt;
  }
  if (xs.size() > kMaxCoordinates) {
    *why = fmt::format("chart '{}' has {} real-valued signals and states; linearize takes at most {} (linearise a "
                       "smaller system)",
                       c.name, xs.size(), kMaxCoordinates);
    return std::nullopt;
  }
  std::vector<std::size_t> out_index;
  for (const auto& name : o.outputs) {
    const auto s = c.find_signal(name);
    const auto it = s ? std::find_if(xs.begin(), xs.end(), [&](const Coordinate& x) { return x.is_signal && x.slot == s->slot; })
                      : xs.end();
    if (it == xs.end()) {
      std::vector<std::string_view> names;
      for (const auto& x : xs)
        if (x.is_signal) names.push_back(x.name);
      *why = s ? fmt::format("output '{}' is not a REAL or LREAL signal written by a block", name)
               : fmt::format("output '{}' is not a signal of chart '{}'{}", name, c.name, did_you_mean(name, names));
      return std::nullopt;
    }
    out_index.push_back(static_cast<std::size_t>(it - xs.begin()));
    m.outputs.push_back(name);
  }

  Context ctx(chart);
  ctx.run_ticks(m.at_tick);
  const auto n = static_cast<Eigen::Index>(xs.size());
  Eigen::MatrixXd jac(n, n);
  Eigen::MatrixXd bu(n, static_cast<Eigen::Index>(inputs.size()));
  std::vector<bool> keep;
  {
    Differencer d(ctx, xs, m.period_ticks, o.rel_step);
    // First which coordinates matter, from one probe each; then the slopes of those, each with its own step.
    for (Eigen::Index j = 0; j < n; ++j) {
      const Coordinate& x = xs[static_cast<std::size_t>(j)];
      jac.col(j) = d.rough(d.x0()[j], [&](double v) { set(ctx, x, v); }, [&] { return get(ctx, x); });
    }
    keep = read_later(jac, out_index);
    d.judge_only(keep);
    for (Eigen::Index j = 0; j < n; ++j) {
      if (!keep[static_cast<std::size_t>(j)]) continue;
      const Coordinate& x = xs[static_cast<std::size_t>(j)];
      const Column col = d.column(d.x0()[j], [&](double v) { set(ctx, x, v); }, [&] { return get(ctx, x); });
      jac.col(j) = col.slope;
      if (col.kink) m.kinks.push_back(x.name);
    }
    for (std::size_t k = 0; k < inputs.size(); ++k) {
      const Input& u = inputs[k];
      const Column col = d.column(get(ctx, u), [&](double v) { set(ctx, u, v); }, [&] { return get(ctx, u); });
      bu.col(static_cast<Eigen::Index>(k)) = col.slope;
      if (col.kink) m.kinks.push_back(u.name);
    }
  }  // the context is back at the operating point
  if (!jac.allFinite() || !bu.allFinite()) {
    *why = fmt::format("the chart does not stay finite around t = {} s: no linear model there",
                       static_cast<double>(m.at_tick * c.base_clock_ns) * 1e-9);
    return std::nullopt;
  }

  std::vector<Eigen::Index> kept;
  for (std::size_t j = 0; j < xs.size(); ++j)
    if (keep[j]) {
      kept.push_back(static_cast<Eigen::Index>(j));
      m.states.push_back(xs[j].name);
    }
  const auto nk = static_cast<Eigen::Index>(kept.size());
  m.a.resize(nk, nk);
  m.b.resize(nk, bu.cols());
  m.c = Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(out_index.size()), nk);
  for (Eigen::Index i = 0; i < nk; ++i) {
    for (Eigen::Index j = 0; j < nk; ++j) m.a(i, j) = jac(kept[static_cast<std::size_t>(i)], kept[static_cast<std::size_t>(j)]);
    m.b.row(i) = bu.row(kept[static_cast<std::size_t>(i)]);
  }
  for (std::size_t r = 0; r < out_index.size(); ++r) {
    const auto pos = std::find(kept.begin(), kept.end(), static_cast<Eigen::Index>(out_index[r])) - kept.begin();
    m.c(static_cast<Eigen::Index>(r), pos) = 1.0;
  }
  return m;
}

std::vector<Pole> poles(const LinearModel& m) {
  std::vector<Pole> ps;
  if (m.a.rows() == 0) return ps;
  const Eigen::EigenSolver<Eigen::MatrixXd> es(m.a, true);
  const auto& ev = es.eigenvalues();
  const auto& vecs = es.eigenvectors();
  for (Eigen::Index k = 0; k < ev.size(); ++k) {
    Pole p;
    p.z = ev[k];
    p.s = std::abs(p.z) == 0.0 ? std::complex<double>(-std::numeric_limits<double>::infinity(), 0)
                               : std::log(p.z) / m.period_s;
    Eigen::Index i = 0;
    vecs.col(k).cwiseAbs().maxCoeff(&i);
    p.dominant = m.states[static_cast<std::size_t>(i)];
    ps.push_back(std::move(p));
  }
  std::stable_sort(ps.begin(), ps.end(), [](const Pole& x, const Pole& y) {
    if (std::abs(x.z) != std::abs(y.z)) return std::abs(x.z) > std::abs(y.z);
    return x.z.imag() > y.z.imag();
  });
  return ps;
}

std::complex<double> frequency_response(const LinearModel& m, std::size_t output, std::size_t input, double omega) {
  using Cd = std::complex<double>;
  const Cd z = std::exp(Cd(0, omega * m.period_s));
  const Eigen::MatrixXcd lhs = z * Eigen::MatrixXcd::Identity(m.a.rows(), m.a.cols()) - m.a.cast<Cd>();
  const Eigen::VectorXcd x = lhs.partialPivLu().solve(m.b.col(static_cast<Eigen::Index>(input)).cast<Cd>());
  return (m.c.row(static_cast<Eigen::Index>(output)).cast<Cd>() * x).value();
}

std::complex<double> deml_f1(const F1Params& p, std::complex<double> s) {
  const double b1 = (p.bm_hat + p.h + p.jm_hat * p.k) / p.jm, c0 = p.k * (p.bm_hat + p.h) / p.jm;
  const double d1 = (p.bm + p.h + p.jm_hat * p.k) / p.jm;
  return ((p.jm_hat / p.jm) * s * s + b1 * s + c0) / (s * s + d1 * s + c0);
}

PoleKind classify(const Pole& p, double tolerance) {
  const double r = std::abs(p.z);
  if (r == 0.0) return PoleKind::Delay;
  if (r > 1 + tolerance) return PoleKind::Unstable;
  if (r >= 1 - tolerance) return PoleKind::Marginal;
  return PoleKind::Stable;
}

std::string describe_marginal(const Pole& p, double period_s) {
  const double angle = std::abs(std::arg(p.z));
  const std::string who = p.dominant.empty() ? std::string() : " (" + p.dominant + ")";
  // Within the tolerance in angle too: a real pole's eigenvalue may carry a rounding-sized imaginary part.
  if (angle <= kMarginalTolerance) return "free integrator" + who;
  if (std::numbers::pi - angle <= kMarginalTolerance) return "sign flip every period" + who;
  return fmt::format("undamped oscillation at {:.4g} Hz{}", angle / (2 * std::numbers::pi * period_s), who);
}

}  // namespace fbc
