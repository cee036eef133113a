#pragma once
/// What the author of a plugin includes: the plugin-API version, tandem::register_block (from
/// registry.hpp) and the TANDEM_PLUGIN entry-point macro. A plugin is a shared library (a CMake
/// MODULE linked to tandem::framework) whose one source file ends with
///
///     void register_blocks(tandem::BlockRegistry& registry) {
///       tandem::register_block<RateLimiter>(registry);
///     }
///     TANDEM_PLUGIN(register_blocks)
///
/// tandem loads it when a diagram names it under `plugins:` (see plugin_loader.hpp). This header
/// brings in registry.hpp and through it everything a block needs: block.hpp (the Block base
/// class), block_declaration.hpp, context.hpp (its run-time values), parameters.hpp,
/// sample_time.hpp, report.hpp and error.hpp.

#include <memory>

#include "tandem/registry.hpp"

/// The version of the binary interface between tandem and its plugins: the layout and virtual
/// functions of Block, Context, Parameters, BlockDeclaration, ParameterDeclaration and
/// BlockRegistry. Version 2: blocks declare their parameters and ports once (declare()).
/// Version 3: Block's compiler data behind one pointer. Version 4: parameters are tandem's own
/// value tree (value.hpp), no yaml-cpp type in any header. Version 5: ports have a unit
/// (PortDeclaration::unit_text). Version 6: Parameters keeps its locations compactly
/// (block_location() returns a copy), Block's compiler data is smaller. Version 7: Block's
/// virtual scalar_operation() (chains fused on the minor steps). tandem refuses a plugin
/// that reports another version. Raised whenever one of those changes.
#define TANDEM_PLUGIN_API_VERSION 7

namespace tandem {

/// Name of the exported `extern "C" int ()` that returns the plugin's API version.
inline constexpr const char* kPluginVersionSymbol = "tandem_plugin_api_version";
/// Name of the exported `extern "C" void (tandem::BlockRegistry&)` that registers its blocks.
inline constexpr const char* kPluginRegisterSymbol = "tandem_plugin_register";

}  // namespace tandem

/// Defines the two entry points of a plugin: `tandem_plugin_api_version()`, which returns the
/// TANDEM_PLUGIN_API_VERSION this plugin was compiled with, and `tandem_plugin_register(registry)`,
/// which calls `register_function(registry)`. `register_function` is a function
/// `void (tandem::BlockRegistry&)` that calls tandem::register_block for each block. Use it once
/// per plugin, at namespace scope.
#define TANDEM_PLUGIN(register_function)                                              \
  extern "C" __attribute__((visibility("default"))) int tandem_plugin_api_version() { \
    return TANDEM_PLUGIN_API_VERSION;                                                 \
  }                                                                                   \
  extern "C" __attribute__((visibility("default"))) void tandem_plugin_register(      \
      ::tandem::BlockRegistry& registry) {                                            \
    register_function(registry);                                                      \
  }

// A plugin registers its blocks when tandem calls its entry point, into the registry tandem
// hands over; a static initialiser would register them behind the loader's back (unchecked,
// and at dlopen time, where an error cannot be reported). So in a plugin this is an error.
#undef TANDEM_REGISTER_BLOCK
#define TANDEM_REGISTER_BLOCK(Class)                                                \
  static_assert(sizeof(Class) == 0,                                                 \
                "a plugin registers its blocks with tandem::register_block<Class>(" \
                "registry) in the function it passes to TANDEM_PLUGIN, not with "   \
                "TANDEM_REGISTER_BLOCK");
