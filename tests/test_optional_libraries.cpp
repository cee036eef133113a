// Libraries only some runs use are loaded when a run needs them (OptionalLibrary): a plain run
// loads neither libmatio with HDF5, nor libzip, nor the scope's cpp-httplib with OpenSSL; a
// MAT log loads libmatio; a library that cannot be loaded is a clear failure naming it.

#include <gtest/gtest.h>

#include <cstdlib>
#include <string>

#include "harness.hpp"
#include "tandem/embed/optional_library.hpp"
#include "tandem/error.hpp"

namespace {

const std::string kMsd =
    std::string(TANDEM_SOURCE_DIR) + "/diagrams/examples/mass_spring_damper.yaml";

/// stderr of `tandem ARGUMENTS` with the dynamic loader naming every library it opens.
std::string loaded_libraries(const std::string& arguments) {
  setenv("LD_DEBUG", "files", 1);
  const auto result = tandem::testing::run_tandem(arguments);
  unsetenv("LD_DEBUG");
  EXPECT_EQ(result.code, 0) << result.err.substr(result.err.size() > 2000 ? result.err.size() - 2000
                                                                          : 0);
  return result.err;
}

TEST(OptionalLibraries, APlainRunLoadsNoneOfThem) {
  const std::string loaded = loaded_libraries("run " + kMsd + " --duration 0.01 --no-log");
  ASSERT_NE(loaded.find("libtandem_framework"), std::string::npos);  // the loader did report
  for (const char* library :
       {"libmatio", "libhdf5", "libzip", "libcpp-httplib", "libssl", "libcurl", "libtandem_scope"})
    EXPECT_EQ(loaded.find(library), std::string::npos) << library << " was loaded";
}

TEST(OptionalLibraries, AMatLogLoadsLibmatio) {
  const std::string loaded =
      loaded_libraries("run " + kMsd + " --duration 0.01 --log optional_libraries.mat");
  EXPECT_NE(loaded.find("libmatio"), std::string::npos);
  EXPECT_EQ(loaded.find("libcpp-httplib"), std::string::npos);
}

TEST(OptionalLibraries, AMissingLibraryIsAFailureNamingItAndWhatNeedsIt) {
  tandem::OptionalLibrary library("libtandem_no_such_library.so.7", "a test of the message");
  EXPECT_FALSE(library.loaded());
  try {
    library.symbol("anything");
    FAIL() << "a missing library was loaded";
  } catch (const tandem::RuntimeFailure& failure) {
    const std::string message = failure.what();
    EXPECT_NE(message.find("cannot load libtandem_no_such_library.so.7, which a test of the "
                           "message needs"),
              std::string::npos)
        << message;
  }
  tandem::OptionalLibrary libm("libm.so.6", "a test of a missing function");
  EXPECT_NE(libm.function<double (*)(double)>("cos"), nullptr);
  EXPECT_TRUE(libm.loaded());
  try {
    libm.symbol("tandem_no_such_function");
    FAIL() << "a missing function was found";
  } catch (const tandem::RuntimeFailure& failure) {
    EXPECT_NE(std::string(failure.what()).find("no function tandem_no_such_function in libm.so.6"),
              std::string::npos)
        << failure.what();
  }
}

}  // namespace
