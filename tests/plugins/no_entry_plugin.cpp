// A shared library that is not a tandem plugin: it exports a function, but not the entry
// points of TANDEM_PLUGIN.

extern "C" int tandem_test_not_a_plugin() { return 42; }
