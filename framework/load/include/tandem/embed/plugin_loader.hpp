#pragma once
/// The plugin loader: finds the shared libraries a diagram names under `plugins:`, opens them,
/// checks their plugin-API version and adds their blocks to a registry, all or nothing.

#include <string>

#include "tandem/embed/diagram_spec.hpp"
#include "tandem/registry.hpp"

namespace tandem {

/// Loads the plugins of `spec` and, recursively, of the diagrams its subsystems include, in
/// the order they are written, into `registry`. See load_plugin().
void load_plugins(const DiagramSpec& spec, BlockRegistry& registry);

/// Loads one plugin into `registry`.
///
/// `plugin.path` is used as is if absolute. Otherwise it is looked up relative to the folder of
/// the diagram that names it (`plugin.location.file`), then in each folder of the
/// colon-separated environment variable TANDEM_PLUGIN_PATH, in order; a name without a `.so`
/// suffix also matches `lib<name>.so` and `<name>.so` there. The library is opened with
/// dlopen(RTLD_NOW | RTLD_LOCAL) and stays loaded until the process ends.
///
/// Its blocks are registered into a staging registry first and added to `registry` only if
/// none of their types is there already, so a plugin that fails adds nothing. Loading the same
/// file (by canonical path) into the same registry again does nothing.
///
/// Throws DiagramError located at `plugin.location` if the file is not found, cannot be opened
/// (with dlerror()'s text), lacks the entry points of TANDEM_PLUGIN, reports another
/// TANDEM_PLUGIN_API_VERSION, throws while registering, or registers a type `registry` already
/// has (built in or from another plugin).
void load_plugin(const PluginSpec& plugin, BlockRegistry& registry);

/// The canonical path of the plugin that registered `entry`, or "" for a block built into the
/// program.
std::string plugin_file(const BlockRegistry::Entry& entry);

}  // namespace tandem
