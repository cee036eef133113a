#include "tandem/embed/simulator.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <exception>
#include <stdexcept>

#include "all_finite.hpp"
#include "crossing_locator.hpp"
#include "running_call.hpp"
#include "scalar_kernel.hpp"
#include "tandem/embed/compiler.hpp"
#include "tandem/embed/interruption.hpp"
#include "tandem/embed/log_writer.hpp"
#include "tandem/embed/run_summary.hpp"
#include "tandem/embed/scope_buffer.hpp"
#include "tandem/embed/signal_recorder.hpp"
#include "tandem/embed/solver_factory.hpp"
#include "tandem/error.hpp"
#include "tandem/parameter_declaration.hpp"
#include "tick_schedule.hpp"

namespace tandem {

Simulator::Simulator(CompiledDiagram diagram, SimulatorOptions options)
    : shared_(std::make_shared<const CompiledDiagram>(std::move(diagram))),
      diagram_(*shared_),
      options_(std::move(options)) {
  // The only owner: the compiler's blocks are this run's.
  for (const auto& block : diagram_.blocks) blocks_.push_back(block.block.get());
  settings_ = &diagram_.spec;
  set_up();
}

Simulator::Simulator(std::shared_ptr<const CompiledDiagram> diagram, SimulatorOptions options,
                     std::optional<RunInstance> run)
    : shared_(diagram ? std::move(diagram)
                      : throw std::invalid_argument("a run needs a compiled diagram")),
      diagram_(*shared_),
      options_(std::move(options)) {
  if (run) {
    own_blocks_ = std::move(run->blocks);
    own_settings_ = std::move(run->settings);
    settings_ = &*own_settings_;
  } else {
    own_blocks_ = instantiate_blocks(diagram_);
    settings_ = &diagram_.spec;
  }
  if (own_blocks_.size() != diagram_.blocks.size())
    throw std::invalid_argument("a run needs one block per block of the diagram");
  for (const auto& block : own_blocks_) blocks_.push_back(block.get());
  set_up();
}

void Simulator::set_up() {
  const auto& spec = *settings_;
  total_ticks_ = static_cast<std::int64_t>(std::llround(spec.duration * spec.rate));
  signals_.assign(static_cast<std::size_t>(diagram_.signal_size), 0.0);
  state_.assign(static_cast<std::size_t>(diagram_.state_size), 0.0);
  derivative_.assign(static_cast<std::size_t>(diagram_.state_size), 0.0);
  discrete_state_.assign(static_cast<std::size_t>(diagram_.discrete_state_size), 0.0);

  // Spans first (their storage must not move), then one Context per block pointing at them.
  std::size_t span_count = 0;
  for (const auto& block : diagram_.blocks)
    span_count += block.input_offsets.size() + block.output_offsets.size();
  spans_.reserve(span_count);
  std::vector<std::pair<std::size_t, std::size_t>> first_span;
  for (const auto& block : diagram_.blocks) {
    const std::size_t inputs = spans_.size();
    for (std::size_t i = 0; i < block.input_offsets.size(); ++i)
      spans_.push_back({signals_.data() + block.input_offsets[i], block.input_widths[i]});
    const std::size_t outputs = spans_.size();
    for (std::size_t o = 0; o < block.output_offsets.size(); ++o)
      spans_.push_back({signals_.data() + block.output_offsets[o], block.output_widths[o]});
    first_span.emplace_back(inputs, outputs);
  }
  for (std::size_t b = 0; b < diagram_.blocks.size(); ++b) {
    const auto& block = diagram_.blocks[b];
    const double period = block.rate == Rate::kDiscrete
                              ? diagram_.step * static_cast<double>(block.period_ticks)
                              : diagram_.step;
    contexts_.emplace_back(
        &point_, spans_.data() + first_span[b].first, spans_.data() + first_span[b].second,
        block.state_offset, blocks_[b]->continuous_state_size(),
        Span{discrete_state_.data() + block.discrete_offset, blocks_[b]->discrete_state_size()},
        period);
  }
  schedule_ = std::make_unique<TickSchedule>(diagram_, blocks_, contexts_,
                                             !options_.minor_steps_compute_all);
  for (const ScheduledCall& call : schedule_->minor_outputs())
    contexts_[static_cast<std::size_t>(call.index)].set_minor_reads(
        schedule_->minor_reads_of(call.index));
  if (options_.fuse_scalar_blocks) schedule_->fuse_scalar_blocks();
  // The held outputs a multistep solver's history depends on: those the minor steps read.
  for (int b : diagram_.order) {
    const auto& block = diagram_.blocks[b];
    if (block.rate != Rate::kContinuous)
      for (std::size_t o = 0; o < block.output_offsets.size(); ++o)
        if (schedule_->read_in_minor_steps(b, static_cast<int>(o)))
          held_ranges_.emplace_back(block.output_offsets[o], block.output_widths[o]);
  }
  std::size_t held = 0;
  for (const auto& range : held_ranges_) held += static_cast<std::size_t>(range.second);
  held_snapshot_.assign(held, 0.0);

  if (diagram_.state_size > 0)
    solver_ = make_solver(spec.solver, *this, state_.data(), diagram_.state_size, diagram_.step);
  compare_held_inputs_ = solver_ && solver_->needs_restart_at_input_changes();
  for (int b : diagram_.order) {
    const int count = blocks_[b]->zero_crossing_count();
    if (count == 0) continue;
    event_blocks_.push_back({b, crossing_count_, count});
    for (int i = 0; i < count; ++i) {
      directions_.push_back(blocks_[b]->zero_crossing_direction(i));
      function_block_.push_back(static_cast<int>(event_blocks_.size()) - 1);
    }
    crossing_count_ += count;
  }
  if (crossing_count_ > 0) {
    const auto n = static_cast<std::size_t>(crossing_count_);
    g_start_.assign(n, 0.0);
    g_end_.assign(n, 0.0);
    g_trial_.assign(n, 0.0);
    g_last_.assign(n, 0.0);
    crossed_.assign(n, 0);
    x_start_.assign(state_.size(), 0.0);
    if (solver_ && spec.solver.locate_events) {
      std::vector<int> directions;
      for (const auto direction : directions_)
        directions.push_back(direction == CrossingDirection::kRising    ? 1
                             : direction == CrossingDirection::kFalling ? -1
                                                                        : 0);
      solver_->watch_crossings(crossing_count_, directions.data());
    }
  }
  reuse_major_outputs_ = solver_ && solver_->first_evaluation_at_the_state() &&
                         crossing_count_ == 0 && !options_.minor_steps_compute_all;
  for (const ScheduledCall& call : schedule_->minor_outputs())
    if (call.block->has_update()) reuse_major_outputs_ = false;
  if (options_.write_log && !diagram_.logged.empty()) {
    log_path_ = log_file_of(spec.name, spec.log.file, options_.log_file);
    logger_ = open_log_writer(log_path_, diagram_, spec, total_ticks_ + 1);
  }
  if (options_.realtime) pacer_ = std::make_unique<RealtimePacer>(diagram_.step, options_.overrun);
  if (options_.recorder)
    for (const auto& signal : options_.recorder->signals())
      if (signal.offset < 0 || signal.width < 1 ||
          signal.offset + signal.width > diagram_.signal_size)
        throw std::invalid_argument("recorded signal '" + signal.name +
                                    "' is not in the signal buffer");
  if (options_.scope) {
    std::size_t width = 1;
    for (const auto& signal : options_.scope_signals) {
      if (signal.offset < 0 || signal.width < 1 ||
          signal.offset + signal.width > diagram_.signal_size)
        throw std::invalid_argument("scope signal '" + signal.name +
                                    "' is not in the signal buffer");
      width += static_cast<std::size_t>(signal.width);
    }
    if (options_.scope_events) width += 2;
    if (width != options_.scope->frame_width())
      throw std::invalid_argument("the scope buffer's frames have " +
                                  std::to_string(options_.scope->frame_width()) +
                                  " values, the scope signals need " + std::to_string(width));
  }
}

Simulator::~Simulator() {
  if (logger_) logger_->close();
}

void Simulator::finish() {
  if (logger_ && !logger_->close()) {
    const std::string why = logger_->failure();
    throw RuntimeFailure("the log '" + logger_->path() + "' could not be written completely" +
                         (why.empty() ? std::string() : ": " + why));
  }
}

[[noreturn]] void Simulator::solver_failed(const RuntimeFailure& failure, double t) const {
  // A block's exception inside the solver's callback was held there (it must not cross
  // SUNDIALS' C frames) and is rethrown here, where it is reported.
  if (throwing_block_ >= 0) std::rethrow_exception(block_exception_);
  if (nonfinite_block_ >= 0)
    throw RuntimeFailure("block '" + diagram_.blocks[nonfinite_block_].name +
                             "' produced a non-finite derivative; " + failure.what(),
                         diagram_.blocks[nonfinite_block_].name, t);
  if (failure.has_time()) throw failure;
  // The solver's own failure: at the start of the step it could not complete.
  throw RuntimeFailure(failure.what(), "", t);
}

[[noreturn]] void Simulator::block_failed(int b, const char* hook) const {
  const auto& block = diagram_.blocks[b];
  const std::string where = "block '" + block.name + "' (" + block.type + ") failed in " + hook +
                            "() at t = " + format_number(point_.time) + " s: ";
  try {
    throw;
  } catch (const std::exception& e) {
    throw RuntimeFailure(where + e.what(), block.name, point_.time);
  } catch (...) {
    throw RuntimeFailure(where + "it threw something that is not a std::exception", block.name,
                         point_.time);
  }
}

void Simulator::compute_outputs(const std::vector<ScheduledCall>& calls) {
  point_.state = state_.data();
  point_.derivative = derivative_.data();
  RunningCall current(this, &kOutputHook);  // what a fatal signal names (crash_report.cpp)
  try {
    for (const ScheduledCall& call : calls) {
      current = &call;
      if (call.hits(tick_)) compute_output(call);  // a kernel's call has period 1
    }
  } catch (...) {
    block_failed(current->index, "output");
  }
}

void Simulator::push_scope_frame() {
  options_.scope->push_with([this](double* frame) {
    *frame++ = point_.time;
    for (const auto& signal : options_.scope_signals) {
      std::memcpy(frame, signals_.data() + signal.offset,
                  static_cast<std::size_t>(signal.width) * sizeof(double));
      frame += signal.width;
    }
    if (options_.scope_events) {
      *frame++ = static_cast<double>(events_.count());
      *frame++ = events_.last_time();
    }
  });
}

void Simulator::check_finite() const {
  const std::size_t n = signals_.size();
  if (all_finite(signals_.data(), n)) return;
  for (std::size_t i = 0; i < n; ++i) {
    if (!std::isfinite(signals_[i])) {
      std::string message = "non-finite signal " + diagram_.signal_name(static_cast<int>(i)) +
                            " = " + std::to_string(signals_[i]) +
                            " at t = " + std::to_string(point_.time) + " s";
      if (solver_ && solver_->divergence_hint() != nullptr)
        message += std::string("; ") + solver_->divergence_hint();
      throw RuntimeFailure(message, diagram_.blocks[block_of_signal(static_cast<int>(i))].name,
                           point_.time);
    }
  }
}

int Simulator::block_of_signal(int offset) const {
  for (std::size_t b = 0; b < diagram_.blocks.size(); ++b) {
    const auto& block = diagram_.blocks[b];
    for (std::size_t port = 0; port < block.output_offsets.size(); ++port) {
      const int width = block.output_widths[port];
      if (offset >= block.output_offsets[port] && offset < block.output_offsets[port] + width)
        return static_cast<int>(b);
    }
  }
  return 0;
}

bool Simulator::held_inputs_changed() {
  bool changed = false;
  double* snapshot = held_snapshot_.data();
  for (const auto& [offset, width] : held_ranges_) {
    const std::size_t bytes = static_cast<std::size_t>(width) * sizeof(double);
    if (std::memcmp(snapshot, signals_.data() + offset, bytes) != 0) {
      std::memcpy(snapshot, signals_.data() + offset, bytes);
      changed = true;
    }
    snapshot += width;
  }
  return changed;
}

void Simulator::initialize() {
  tick_ = 0;
  point_.time = 0.0;
  point_.stop_requested = false;
  point_.state = state_.data();
  point_.derivative = derivative_.data();
  std::fill(state_.begin(), state_.end(), 0.0);
  std::fill(discrete_state_.begin(), discrete_state_.end(), 0.0);
  {
    // The initial outputs' list is every block in execution order, with its context.
    static constexpr const char* kInitializeHook = "initialize";
    RunningCall current(this, &kInitializeHook);  // what a fatal signal names (crash_report.cpp)
    try {
      for (const ScheduledCall& call : schedule_->initial_outputs()) {
        current = &call;
        call.block->initialize(*call.context);
      }
    } catch (...) {
      block_failed(current->index, "initialize");
    }
    current = nullptr;
  }
  compute_outputs(schedule_->initial_outputs());
  major_outputs_current_ = reuse_major_outputs_;
  major_time_ = point_.time;
  check_finite();
  if (logger_) logger_->write(point_.time, signals_.data());
  if (options_.recorder) options_.recorder->write(point_.time, signals_.data());
  if (options_.scope) push_scope_frame();
  // The functions where the run starts, with the modes settled as the first tick settles
  // them: a jump at the first tick's updates (a block that asks for an event there) is an
  // event at t = 0, as at every later tick.
  if (crossing_count_ > 0) {
    settle_modes();
    g_last_valid_ = evaluate_crossings(0.0, state_.data(), g_last_.data());
    point_.state = state_.data();
    point_.derivative = derivative_.data();
  }
  if (compare_held_inputs_) held_inputs_changed();
  if (solver_) solver_->reset(0.0);
  initialized_ = true;
  if (pacer_) pacer_->start();
}

void Simulator::step() {
  if (!initialized_) initialize();
  if (pacer_) pacer_->begin_step();
  RunningCall current(this, &kUpdateHook);  // what a fatal signal names (crash_report.cpp)
  try {
    for (const ScheduledCall& call : schedule_->updates(tick_)) {
      current = &call;
      if (call.hits(tick_)) call.block->update(*call.context);
    }
  } catch (...) {
    block_failed(current->index, "update");
  }
  current = nullptr;  // the updates are done: a crash in the solver is none of theirs
  const double t_next = static_cast<double>(tick_ + 1) / diagram_.spec.rate;
  if (crossing_count_ > 0) {
    if (compare_held_inputs_ && held_inputs_changed()) {
      solver_->reset(point_.time);
      ++solver_resets_;
    }
    integrate_with_events(t_next);
  } else if (solver_) {
    if (compare_held_inputs_ && held_inputs_changed()) {
      solver_->reset(point_.time);
      ++solver_resets_;
    }
    const double t = point_.time;
    nonfinite_block_ = -1;
    throwing_block_ = -1;
    try {
      solver_->advance(t_next);
    } catch (const RuntimeFailure& failure) {
      solver_failed(failure, t);
    }
  }
  ++tick_;
  point_.time = t_next;
  compute_outputs(schedule_->outputs(tick_));
  major_outputs_current_ = reuse_major_outputs_;
  major_time_ = point_.time;
  check_finite();
  if (logger_) logger_->write(point_.time, signals_.data());
  if (options_.recorder) options_.recorder->write(point_.time, signals_.data());
  if (options_.scope) push_scope_frame();
  if (pacer_) pacer_->end_step(point_.time);
}

void Simulator::run() {
  if (!initialized_) initialize();
  // A SIGINT or SIGTERM (interruption.hpp) ends the run at the end of the current step.
  const std::int64_t interval = std::max(1, options_.stop_check_interval);
  while (tick_ < total_ticks_ && !point_.stop_requested) {
    if (const int signal = interruption_signal(); signal != 0) {
      interruption_ = signal;
      break;
    }
    if (options_.stop_check && tick_ % interval == 0) {
      if (const int signal = options_.stop_check(options_.stop_check_context); signal != 0) {
        interruption_ = signal;
        break;
      }
    }
    step();
  }
  finish();
}

void Simulator::advance_to(double t) {
  if (!initialized_) initialize();
  const auto target = static_cast<std::int64_t>(std::llround(t * diagram_.spec.rate));
  while (tick_ < target) step();
}

bool Simulator::evaluate_crossings(double t, const double* x, double* g) {
  point_.time = t;
  point_.state = x;
  point_.derivative = derivative_.data();  // where the minor steps' kernels write derivatives
  const char* hook = "output";
  RunningCall current(this, &hook);  // what a fatal signal names (crash_report.cpp)
  try {
    point_.minor_step = true;
    for (const ScheduledCall& call : schedule_->minor_outputs()) {
      current = &call;
      compute_output(call);
    }
    point_.minor_step = false;
    hook = "zero_crossings";
    current = nullptr;
    for (const auto& event : event_blocks_)
      blocks_[event.index]->zero_crossings(contexts_[event.index], g + event.offset);
  } catch (...) {
    point_.minor_step = false;
    const int b = hook[0] == 'z' ? -1 : current->index;
    try {
      if (b >= 0) block_failed(b, hook);
      for (const auto& event : event_blocks_)  // the one that threw: the first that does again
        try {
          blocks_[event.index]->zero_crossings(contexts_[event.index], g + event.offset);
        } catch (...) {
          block_failed(event.index, hook);
        }
      throw;
    } catch (...) {
      block_exception_ = std::current_exception();
      throwing_block_ = b;
    }
    return false;
  }
  const bool finite = all_finite(g, static_cast<std::size_t>(crossing_count_));
  if (!finite)
    for (int i = 0; i < crossing_count_; ++i)
      if (!std::isfinite(g[i])) {
        nonfinite_block_ = event_blocks_[static_cast<std::size_t>(function_block_[i])].index;
        break;
      }
  return finite;
}

bool Simulator::find_crossings(const double* before, const double* after) {
  bool any = false;
  for (int i = 0; i < crossing_count_; ++i) {
    crossed_[i] = crossing_of(directions_[i], before[i], after[i]);
    any |= crossed_[i] != 0;
  }
  return any;
}

void Simulator::apply_events(double t, int& events_in_tick) {
  point_.time = t;
  point_.state = state_.data();
  point_.derivative = derivative_.data();
  // The handlers see the inputs at the event: the continuous outputs computed there.
  compute_outputs(schedule_->continuous_outputs());
  for (const auto& event : event_blocks_) {
    const int* crossed = crossed_.data() + event.offset;
    bool any = false;
    for (int i = 0; i < event.count; ++i) {
      if (crossed[i] == 0) continue;
      any = true;
      events_.add({t, event.index, i, crossed[i]});
    }
    if (!any) continue;
    if (++events_in_tick > settings_->solver.max_events_per_tick) {
      const auto& block = diagram_.blocks[static_cast<std::size_t>(event.index)];
      throw RuntimeFailure(
          "block '" + block.name + "' (" + block.type + "): more than " +
              std::to_string(settings_->solver.max_events_per_tick) +
              " events within one base step at t = " + format_number(t) +
              " s: the run chatters (a Zeno point, or a switch that undoes itself); give "
              "solver.max_events_per_tick to allow more",
          block.name, t);
    }
    try {
      blocks_[event.index]->handle_event(contexts_[event.index], crossed);
    } catch (...) {
      block_failed(event.index, "handle_event");
    }
  }
  settle_modes();
  if (solver_) solver_->reset(t);
}

void Simulator::settle_modes() {
  compute_outputs(schedule_->continuous_outputs());
  for (const auto& event : event_blocks_) {
    try {
      blocks_[event.index]->settle(contexts_[event.index]);
    } catch (...) {
      block_failed(event.index, "settle");
    }
  }
}

void Simulator::integrate_with_events(double t_next) {
  const auto n = static_cast<std::size_t>(crossing_count_);
  const bool locate = settings_->solver.locate_events;
  const bool native = solver_ && locate && solver_->locates_crossings();
  int events_in_tick = 0;
  double t = point_.time;
  auto evaluate = [&](double at, double* g) {
    nonfinite_block_ = -1;
    throwing_block_ = -1;
    if (evaluate_crossings(at, state_.data(), g)) return;
    if (throwing_block_ >= 0 || block_exception_) std::rethrow_exception(block_exception_);
    throw RuntimeFailure(
        "block '" + diagram_.blocks[nonfinite_block_].name +
            "' has a zero-crossing function that is not finite at t = " + format_number(at) + " s",
        diagram_.blocks[nonfinite_block_].name, at);
  };
  // A crossing at the tick itself: held inputs that jumped there, outputs computed anew.
  point_.time = t;
  point_.state = state_.data();
  settle_modes();
  evaluate(t, g_start_.data());
  if (g_last_valid_ && find_crossings(g_last_.data(), g_start_.data())) {
    apply_events(t, events_in_tick);
    evaluate(t, g_start_.data());
  }
  auto advance = [&](double to) {
    if (!solver_) return;
    nonfinite_block_ = -1;
    throwing_block_ = -1;
    try {
      solver_->advance(to);
    } catch (const RuntimeFailure& failure) {
      solver_failed(failure, t);
    }
  };
  while (t < t_next) {
    double t_event = t_next;
    if (native) {
      nonfinite_block_ = -1;
      throwing_block_ = -1;
      try {
        t_event = solver_->advance_to_crossing(t_next, crossed_.data());
      } catch (const RuntimeFailure& failure) {
        solver_failed(failure, t);
      }
      if (t_event >= t_next) break;
      // CVODE's directions are its own; keep to the declared ones.
      evaluate(t_event, g_end_.data());
      for (std::size_t i = 0; i < n; ++i)
        if (crossed_[i] != 0 && directions_[i] != CrossingDirection::kEither)
          crossed_[i] =
              (directions_[i] == CrossingDirection::kRising) == (crossed_[i] > 0) ? crossed_[i] : 0;
    } else {
      std::copy(state_.begin(), state_.end(), x_start_.begin());
      const double t_start = t;
      advance(t_next);
      evaluate(t_next, g_end_.data());
      if (!find_crossings(g_start_.data(), g_end_.data())) break;
      if (locate) {
        // Re-integrated from the step's start to each trial time.
        const auto located = locate_crossing(
            t_start, t_next, g_start_.data(), g_end_.data(), g_trial_.data(), crossing_count_,
            directions_.data(), settings_->solver.event_tolerance, [&](double at, double* g) {
              std::copy(x_start_.begin(), x_start_.end(), state_.begin());
              if (solver_) solver_->reset(t_start);
              advance(at);
              evaluate(at, g);
            });
        t_event = located.after;
        std::copy(x_start_.begin(), x_start_.end(), state_.begin());
        if (solver_) solver_->reset(t_start);
        advance(t_event);
        find_crossings(g_start_.data(), g_end_.data());
      }
    }
    apply_events(t_event, events_in_tick);
    t = t_event;
    evaluate(t, g_start_.data());
  }
  // The functions where the tick ends, before its updates: a jump at the next tick is an event.
  if (native || t >= t_next)
    evaluate(t_next, g_last_.data());
  else
    std::copy(g_end_.begin(), g_end_.end(), g_last_.begin());
  g_last_valid_ = true;
  point_.state = state_.data();
  point_.derivative = derivative_.data();
}

bool Simulator::evaluate_derivatives(double t, const double* x, double* xdot) {
  point_.time = t;
  point_.state = x;
  point_.derivative = xdot;
  const char* hook = "output";
  RunningCall current(this, &hook);  // what a fatal signal names (crash_report.cpp)
  // At the state and time of the major step just computed: its outputs are these (the held
  // inputs have not changed since, and nothing on the minor steps keeps a mode).
  const bool outputs_current = major_outputs_current_ && x == state_.data() && t == major_time_;
  major_outputs_current_ = false;
  try {
    if (!outputs_current) {
      point_.minor_step = true;
      for (const ScheduledCall& call : schedule_->minor_outputs()) {
        current = &call;
        compute_output(call);
      }
      point_.minor_step = false;
    }
    hook = "derivatives";
    // The minor steps' kernels write some derivatives themselves (scalar_kernel.hpp).
    const auto& derivatives =
        outputs_current ? schedule_->derivatives() : schedule_->derivatives_after_minor_outputs();
    for (const ScheduledCall& call : derivatives) {
      current = &call;
      call.block->derivatives(*call.context);
    }
  } catch (...) {
    point_.minor_step = false;
    // Held until the solver has returned (see step()); the solver sees a failed evaluation.
    try {
      block_failed(current->index, hook);
    } catch (...) {
      block_exception_ = std::current_exception();
      throwing_block_ = current->index;
    }
    return false;
  }
  // One pass over the whole derivative; the block is looked for only when one is not finite.
  if (all_finite(xdot, static_cast<std::size_t>(diagram_.state_size))) return true;
  for (const ScheduledCall& call : schedule_->derivatives()) {
    const auto& block = diagram_.blocks[static_cast<std::size_t>(call.index)];
    for (int i = 0; i < call.block->continuous_state_size(); ++i)
      if (!std::isfinite(xdot[block.state_offset + i])) nonfinite_block_ = call.index;
    if (nonfinite_block_ >= 0) break;
  }
  return false;
}

Report Simulator::report() const {
  std::vector<std::pair<int, ReportEntry>> entries;
  for (std::size_t b = 0; b < diagram_.blocks.size(); ++b) {
    Report part;
    try {
      blocks_[b]->report(contexts_[b], part);
    } catch (...) {
      block_failed(static_cast<int>(b), "report");
    }
    for (auto& entry : part) entries.emplace_back(static_cast<int>(b), std::move(entry));
  }
  Report report;
  for (const auto& [b, entry] : entries) {
    // `name` captured by an init-capture: clang before 16 cannot capture a structured binding.
    const auto same = std::count_if(
        entries.begin(), entries.end(),
        [&name = entry.name](const auto& other) { return other.second.name == name; });
    ReportEntry named = entry;
    if (same > 1) named.name = diagram_.blocks[b].name + "." + entry.name;
    report.push_back(std::move(named));
  }
  return report;
}

Context::ConstVector Simulator::signal(const std::string& block_port) const {
  const auto dot = block_port.rfind('.');  // blocks in subsystems have dotted names
  const int b = diagram_.find_block(block_port.substr(0, dot));
  if (dot != std::string::npos && b >= 0) {
    const auto& block = diagram_.blocks[b];
    const auto& outputs = block.block->outputs();
    for (std::size_t o = 0; o < outputs.size(); ++o)
      if (outputs[o].name == block_port.substr(dot + 1))
        return {signals_.data() + block.output_offsets[o], block.output_widths[o]};
  }
  throw DiagramError({}, "no output '" + block_port + "' in the diagram");
}

}  // namespace tandem
