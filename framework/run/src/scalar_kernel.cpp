#include "scalar_kernel.hpp"

#include <algorithm>

namespace tandem {

namespace {

using Code = ScalarKernel::Code;

Code code_of(ScalarOperation::Kind kind, bool carried) {
  switch (kind) {
    case ScalarOperation::Kind::kScale:
      return carried ? Code::kScaleCarried : Code::kScaleLoaded;
    case ScalarOperation::Kind::kCopy:
      return carried ? Code::kCopyCarried : Code::kCopyLoaded;
    case ScalarOperation::Kind::kFunction:
      return carried ? Code::kFunctionCarried : Code::kFunctionLoaded;
    case ScalarOperation::Kind::kProduct:
      return carried ? Code::kProductCarried : Code::kProductLoaded;
    case ScalarOperation::Kind::kState:
      return Code::kState;
    case ScalarOperation::Kind::kSignedSum:
      break;
  }
  return carried ? Code::kSumCarried : Code::kSumLoaded;
}

}  // namespace

void ScalarKernel::add(const ScalarOperation& operation, const double* const* inputs,
                       double* output, int chain_port) {
  Step step;
  step.code = code_of(operation.kind, chain_port >= 0);
  if (step.code == Code::kSumLoaded && operation.input_count == 2)
    step.code = Code::kSumOfTwoLoaded;
  step.chain_port = chain_port;
  step.first_operand = static_cast<int>(operands_.size());
  step.operand_count = operation.input_count;
  step.factor = operation.factor;
  step.function = operation.function;
  step.output = output;
  step.value = operation.input_count > 0 ? inputs[0] : nullptr;
  for (int i = 0; i < operation.input_count; ++i)
    operands_.push_back({inputs[i], operation.kind == ScalarOperation::Kind::kSignedSum
                                        ? operation.signs[i]
                                        : 1.0});
  steps_.push_back(step);
}

void ScalarKernel::add_state(const double* const* state, int index, double* output) {
  Step step;
  step.code = Code::kState;
  step.first_operand = static_cast<int>(operands_.size());
  step.output = output;
  step.state = state;
  step.index = index;
  steps_.push_back(step);
}

void ScalarKernel::add_derivative(double* const* derivative, int index) {
  Step step;
  step.code = Code::kDerivativeCarried;
  step.first_operand = static_cast<int>(operands_.size());
  step.derivative = derivative;
  step.index = index;
  steps_.push_back(step);
}

void ScalarKernel::compute() const {
  double carried = 0.0;  // the previous step's output, kept in a register
  const Operand* const operands = operands_.data();
  // Each case computes as its block does (gain.cpp, math_function.cpp, sum.cpp, product.cpp,
  // zero_order_hold.cpp, integrator.cpp).
  for (const Step& step : steps_) {
    switch (step.code) {
      case Code::kScaleCarried:
        carried = step.factor * carried;
        break;
      case Code::kScaleLoaded:
        carried = step.factor * *step.value;
        break;
      case Code::kCopyCarried:
        break;  // the previous step's output, stored again as this one's
      case Code::kCopyLoaded:
        carried = *step.value;
        break;
      case Code::kFunctionCarried:
        carried = step.function(carried);
        break;
      case Code::kFunctionLoaded:
        carried = step.function(*step.value);
        break;
      case Code::kSumCarried: {
        const Operand* in = operands + step.first_operand;
        const int chain = step.chain_port;
        double y = in[0].sign * (chain == 0 ? carried : *in[0].value);
        // y + -1 * u is y - u on x86 in every mode: exactly so in every rounding mode, a
        // denormal u read as zero by both when denormals are treated as zero, a NaN u kept with
        // its sign by both. One operation fewer on the chain's path than the product.
        for (int i = 1; i < step.operand_count; ++i) {
          const double u = chain == i ? carried : *in[i].value;
          y = in[i].sign < 0.0 ? y - u : y + u;
        }
        carried = y;
        break;
      }
      case Code::kSumOfTwoLoaded: {
        const Operand* in = operands + step.first_operand;
        carried = in[0].sign * *in[0].value + in[1].sign * *in[1].value;
        break;
      }
      case Code::kSumLoaded: {
        const Operand* in = operands + step.first_operand;
        double y = in[0].sign * *in[0].value;
        for (int i = 1; i < step.operand_count; ++i) y += in[i].sign * *in[i].value;
        carried = y;
        break;
      }
      case Code::kProductCarried: {
        const Operand* in = operands + step.first_operand;
        const int chain = step.chain_port;
        double y = chain == 0 ? carried : *in[0].value;
        for (int i = 1; i < step.operand_count; ++i) y *= chain == i ? carried : *in[i].value;
        carried = y;
        break;
      }
      case Code::kProductLoaded: {
        const Operand* in = operands + step.first_operand;
        double y = *in[0].value;
        for (int i = 1; i < step.operand_count; ++i) y *= *in[i].value;
        carried = y;
        break;
      }
      case Code::kState:
        carried = (*step.state)[step.index];
        break;
      case Code::kDerivativeCarried:
        (*step.derivative)[step.index] = carried;
        continue;  // it has no output; the next step may still carry the value
      default:
        __builtin_unreachable();  // every code is a case: no range test before the jump
    }
    *step.output = carried;
  }
}

namespace {

/// How far past a chain's last block its next one is looked for: bounds the search in a large
/// diagram, where a block's reader is almost always near it in the execution order.
constexpr std::size_t kLookahead = 64;
/// The most blocks in one chain: each call passed on the way to a chain's next block is checked
/// against every member, so long chains would make fusing quadratic in a large diagram (chains
/// that follow each other still share a kernel).
constexpr std::size_t kLongestChain = 64;

/// The operation of `call`'s block when it can be part of a chain.
bool fusable(const ScheduledCall& call, ScalarOperation& operation) {
  const Block& block = *call.block;
  if (call.kernel != nullptr || call.period != 1) return false;
  if (block.discrete_state_size() > 0 || block.zero_crossing_count() > 0 || block.has_update())
    return false;
  if (block.outputs().size() != 1 || call.context->output(0).size() != 1) return false;
  if (!block.scalar_operation(operation)) return false;
  const auto& inputs = block.inputs();
  if (operation.kind == ScalarOperation::Kind::kState) {
    // An integrator's output: its one state; its inputs only reach derivatives().
    if (block.continuous_state_size() != 1) return false;
    for (const PortDeclaration& input : inputs)
      if (input.direct_feedthrough) return false;
    return !operation.derivative_is_input || (!inputs.empty() && call.context->input_width(0) == 1);
  }
  if (block.continuous_state_size() > 0) return false;
  const auto count = static_cast<int>(inputs.size());
  if (count != operation.input_count || count < 1) return false;
  for (int i = 0; i < count; ++i)
    if (call.context->input_width(i) != 1) return false;
  if (operation.kind != ScalarOperation::Kind::kSignedSum) return true;
  if (operation.signs == nullptr) return false;
  for (int i = 0; i < count; ++i)  // a carried sum subtracts where the sign is -1
    if (operation.signs[i] != 1.0 && operation.signs[i] != -1.0) return false;
  return true;
}

/// The first input of `call` that its output() reads (direct feedthrough) at `value`, or -1.
int port_reading(const ScheduledCall& call, const double* value) {
  const auto& inputs = call.block->inputs();
  for (std::size_t i = 0; i < inputs.size(); ++i)
    if (inputs[i].direct_feedthrough && call.context->input(static_cast<int>(i)).data() == value)
      return static_cast<int>(i);
  return -1;
}

/// Whether `call` reads the output of any of `members`.
bool reads_any(const ScheduledCall& call, const std::vector<std::size_t>& members,
               const std::vector<ScheduledCall>& calls) {
  for (std::size_t m : members)
    if (port_reading(call, calls[m].context->output(0).data()) >= 0) return true;
  return false;
}

/// Whether, computing `calls` in order (a chain's steps in theirs), no input is read before the
/// call of the list that produces it: the check that fusing kept an order the wires allow.
bool inputs_computed_first(const std::vector<ScheduledCall>& calls) {
  struct Range {
    const double* begin;
    const double* end;
    bool computed;
  };
  std::vector<Range> produced;
  auto for_each_call_port = [&](const auto& read, const auto& write) {
    for (const ScheduledCall& call : calls) {
      if (call.kernel != nullptr) {
        for (const ScalarKernel::Step& step : call.kernel->steps()) {
          for (int i = 0; i < step.operand_count; ++i)
            if (i != step.chain_port)
              read(call.kernel->operands()[static_cast<std::size_t>(step.first_operand + i)].value,
                   1);
          if (step.output != nullptr) write(step.output, 1);
        }
        continue;
      }
      const auto& inputs = call.block->inputs();
      for (std::size_t i = 0; i < inputs.size(); ++i)
        if (inputs[i].direct_feedthrough)  // what output() reads
          read(call.context->input(static_cast<int>(i)).data(),
               call.context->input(static_cast<int>(i)).size());
      const auto outputs = static_cast<int>(call.block->outputs().size());
      for (int o = 0; o < outputs; ++o)
        write(call.context->output(o).data(), call.context->output(o).size());
    }
  };
  for_each_call_port([](const double*, Eigen::Index) {},
                     [&](double* data, Eigen::Index size) {
                       if (size > 0) produced.push_back({data, data + size, false});
                     });
  std::sort(produced.begin(), produced.end(),
            [](const Range& a, const Range& b) { return a.begin < b.begin; });
  auto containing = [&](const double* p) -> Range* {
    auto after = std::upper_bound(produced.begin(), produced.end(), p,
                                  [](const double* q, const Range& r) { return q < r.begin; });
    if (after == produced.begin()) return nullptr;
    Range& range = *(after - 1);
    return p < range.end ? &range : nullptr;
  };
  bool valid = true;
  for_each_call_port(
      [&](const double* data, Eigen::Index size) {
        for (Eigen::Index i = 0; i < size; ++i) {
          const Range* range = containing(data + i);
          if (range != nullptr && !range->computed) valid = false;
        }
      },
      [&](double* data, Eigen::Index size) {
        if (size > 0) containing(data)->computed = true;
      });
  return valid;
}

}  // namespace

std::vector<int> fuse_scalar_blocks(std::vector<ScheduledCall>& calls,
                                    std::vector<std::unique_ptr<ScalarKernel>>& kernels_out,
                                    const std::vector<ScheduledCall>* derivatives) {
  // The blocks whose derivative is their input: the step computing it then writes it too.
  std::vector<const ScheduledCall*> integrators;
  if (derivatives != nullptr)
    for (const ScheduledCall& call : *derivatives) {
      ScalarOperation operation;
      if (fusable(call, operation) && operation.derivative_is_input) integrators.push_back(&call);
    }
  std::vector<int> written;
  // The chains, each (its members, their chain ports) at the place of its last member.
  struct Chain {
    std::vector<std::size_t> members;
    std::vector<int> chain_ports;
  };
  std::vector<Chain> chain_ending_at(calls.size());
  std::vector<char> taken(calls.size(), 0);
  // Each call's operation, asked once (a large diagram has 10^5 of them).
  std::vector<ScalarOperation> operations(calls.size());
  std::vector<char> can_fuse(calls.size(), 0);
  for (std::size_t i = 0; i < calls.size(); ++i) can_fuse[i] = fusable(calls[i], operations[i]);
  for (std::size_t first = 0; first < calls.size(); ++first) {
    if (taken[first] || !can_fuse[first]) continue;
    Chain chain{{first}, {-1}};
    while (chain.members.size() < kLongestChain) {
      const std::size_t tail = chain.members.back();
      const double* tail_output = calls[tail].context->output(0).data();
      std::size_t next = calls.size();
      int port = -1;
      const std::size_t end = std::min(calls.size(), tail + 1 + kLookahead);
      for (std::size_t j = tail + 1; j < end; ++j) {
        port = port_reading(calls[j], tail_output);
        if (!taken[j] && port >= 0 && can_fuse[j]) {
          next = j;
          break;
        }
        // A call that reads a member must still find its output there: the chain ends.
        if (reads_any(calls[j], chain.members, calls)) break;
      }
      if (next == calls.size()) break;
      chain.members.push_back(next);
      chain.chain_ports.push_back(port);
    }
    for (std::size_t m : chain.members) taken[m] = 1;
    chain_ending_at[chain.members.back()] = std::move(chain);
  }
  // Chains that follow each other (a lone fusable block is a chain of one) share one kernel, a
  // call of the step loop instead of one per block; a kernel of one step is left a block call.
  std::vector<ScheduledCall> fused;
  std::vector<std::unique_ptr<ScalarKernel>> kernels;
  std::unique_ptr<ScalarKernel> kernel;
  ScheduledCall kernel_call;
  auto close_kernel = [&] {
    if (!kernel) return;
    if (kernel->steps().size() > 1) {
      kernel_call.kernel = kernel.get();
      kernels.push_back(std::move(kernel));
    }
    fused.push_back(kernel_call);
    kernel.reset();
  };
  for (std::size_t i = 0; i < calls.size(); ++i) {
    if (!taken[i]) {
      close_kernel();
      fused.push_back(calls[i]);
      continue;
    }
    const Chain& chain = chain_ending_at[i];
    if (chain.members.empty()) continue;  // moved to its chain's end
    if (!kernel) kernel = std::make_unique<ScalarKernel>();
    for (std::size_t k = 0; k < chain.members.size(); ++k) {
      const ScheduledCall& call = calls[chain.members[k]];
      const ScalarOperation& operation = operations[chain.members[k]];
      double* output = call.context->output(0).data();
      if (operation.kind == ScalarOperation::Kind::kState) {
        kernel->add_state(&call.context->evaluation_point().state, call.context->state_offset(),
                          output);
      } else {
        std::vector<const double*> inputs;
        for (int p = 0; p < operation.input_count; ++p)
          inputs.push_back(call.context->input(p).data());
        kernel->add(operation, inputs.data(), output, chain.chain_ports[k]);
      }
      for (const ScheduledCall* integrator : integrators)
        if (integrator->context->input(0).data() == output) {
          kernel->add_derivative(&integrator->context->evaluation_point().derivative,
                                 integrator->context->state_offset());
          written.push_back(integrator->index);
        }
    }
    kernel_call = calls[i];  // a kernel's call names its last block
  }
  close_kernel();
  // The search above keeps the order valid; should it not, the blocks are called one by one.
  if (!inputs_computed_first(fused)) return {};
  calls = std::move(fused);
  for (auto& k : kernels) kernels_out.push_back(std::move(k));
  return written;
}

}  // namespace tandem
