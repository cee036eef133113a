// The plugin's entry point: tandem calls register_blocks when a diagram names this library
// under `plugins:`, with the registry the blocks go into.

#include <tandem/plugin.hpp>

#include "rate_limiter.hpp"
#include "relay.hpp"

namespace {

void register_blocks(tandem::BlockRegistry& registry) {
  tandem::register_block<example::RateLimiter>(registry);
  tandem::register_block<example::Relay>(registry);
}

}  // namespace

TANDEM_PLUGIN(register_blocks)
