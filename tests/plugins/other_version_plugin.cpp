// A test plugin built "for another version" of the plugin API: its version entry point reports
// TANDEM_PLUGIN_API_VERSION + 1, so tandem must refuse it without calling the other one.

#include <stdexcept>

#include "tandem/plugin.hpp"

extern "C" __attribute__((visibility("default"))) int tandem_plugin_api_version() {
  return TANDEM_PLUGIN_API_VERSION + 1;
}

extern "C" __attribute__((visibility("default"))) void tandem_plugin_register(
    tandem::BlockRegistry&) {
  throw std::logic_error("tandem called the register entry point of a plugin of another version");
}
