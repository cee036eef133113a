#include "fmu_archive.hpp"

#include <sys/stat.h>
#include <zip.h>

#include <cctype>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <mutex>
#include <sstream>
#include <stdexcept>
#include <vector>

#include "tandem/embed/optional_library.hpp"

namespace tandem::fmu {

namespace fs = std::filesystem;

std::string platform_folder(int fmi_version) {
  return fmi_version == 2 ? "linux64" : "x86_64-linux";
}

namespace {

[[noreturn]] void fail(const std::string& message) { throw std::runtime_error(message); }

/// libzip's functions, from the library loaded when the first FMU is unpacked
/// (OptionalLibrary): a run without an FMU does not load libzip and the OpenSSL it links. The
/// types are those of libzip's header.
struct ZipFunctions {
  decltype(&::zip_open) open;
  decltype(&::zip_error_init_with_code) error_init_with_code;
  decltype(&::zip_error_strerror) error_strerror;
  decltype(&::zip_error_fini) error_fini;
  decltype(&::zip_discard) discard;
  decltype(&::zip_get_num_entries) get_num_entries;
  decltype(&::zip_get_name) get_name;
  decltype(&::zip_fopen_index) fopen_index;
  decltype(&::zip_strerror) strerror;
  decltype(&::zip_fread) fread;
  decltype(&::zip_fclose) fclose;
};

/// The table, loading libzip at the first call (TANDEM_LIBZIP_SONAME, from CMake).
const ZipFunctions& libzip() {
  static OptionalLibrary library(TANDEM_LIBZIP_SONAME, "an fmu block (to unpack the FMU)");
  static const ZipFunctions functions = [] {
    ZipFunctions f{};
    f.open = library.function<decltype(f.open)>("zip_open");
    f.error_init_with_code =
        library.function<decltype(f.error_init_with_code)>("zip_error_init_with_code");
    f.error_strerror = library.function<decltype(f.error_strerror)>("zip_error_strerror");
    f.error_fini = library.function<decltype(f.error_fini)>("zip_error_fini");
    f.discard = library.function<decltype(f.discard)>("zip_discard");
    f.get_num_entries = library.function<decltype(f.get_num_entries)>("zip_get_num_entries");
    f.get_name = library.function<decltype(f.get_name)>("zip_get_name");
    f.fopen_index = library.function<decltype(f.fopen_index)>("zip_fopen_index");
    f.strerror = library.function<decltype(f.strerror)>("zip_strerror");
    f.fread = library.function<decltype(f.fread)>("zip_fread");
    f.fclose = library.function<decltype(f.fclose)>("zip_fclose");
    return f;
  }();
  return functions;
}

/// A new private folder for one FMU's files (mkdtemp makes it mode 0700).
std::string make_private_folder() {
  const char* base = std::getenv("TMPDIR");
  std::string pattern =
      std::string(base != nullptr && *base != '\0' ? base : "/tmp") + "/tandem-fmu-XXXXXX";
  std::vector<char> buffer(pattern.begin(), pattern.end());
  buffer.push_back('\0');
  if (mkdtemp(buffer.data()) == nullptr)
    fail("cannot make a temporary folder for the FMU under " + pattern);
  // Absolute: FMI 3's resource path must be, and FMI 2's is a file:// URI.
  return fs::absolute(buffer.data()).lexically_normal().string();
}

/// Whether a zip entry's name stays inside the folder it is extracted into.
bool safe_entry_name(const std::string& name) {
  if (name.empty() || name.front() == '/' || name.front() == '\\') return false;
  std::istringstream parts(name);
  std::string part;
  while (std::getline(parts, part, '/'))
    if (part == "..") return false;
  return true;
}

/// Extracts every entry of the zip at `path` into `folder`.
void extract(const std::string& path, const std::string& folder) {
  int code = 0;
  zip_t* archive = libzip().open(path.c_str(), ZIP_RDONLY, &code);
  if (archive == nullptr) {
    zip_error_t error;
    libzip().error_init_with_code(&error, code);
    const std::string reason = libzip().error_strerror(&error);
    libzip().error_fini(&error);
    fail("not an FMU: " + path + " is not a zip archive (" + reason + ")");
  }
  struct Closer {
    zip_t* archive;
    ~Closer() { libzip().discard(archive); }
  } closer{archive};
  const zip_int64_t count = libzip().get_num_entries(archive, 0);
  std::vector<char> buffer(1 << 16);
  for (zip_int64_t i = 0; i < count; ++i) {
    const char* raw_name = libzip().get_name(archive, static_cast<zip_uint64_t>(i), 0);
    if (raw_name == nullptr) continue;
    const std::string name = raw_name;
    if (!safe_entry_name(name))
      fail("the FMU " + path + " holds an entry that would be written outside its folder: " + name);
    const fs::path target = fs::path(folder) / name;
    if (name.back() == '/') {
      fs::create_directories(target);
      continue;
    }
    fs::create_directories(target.parent_path());
    zip_file_t* entry = libzip().fopen_index(archive, static_cast<zip_uint64_t>(i), 0);
    if (entry == nullptr)
      fail("cannot read " + name + " in the FMU " + path + ": " + libzip().strerror(archive));
    std::ofstream out(target, std::ios::binary);
    zip_int64_t read = 0;
    while ((read = libzip().fread(entry, buffer.data(), buffer.size())) > 0)
      out.write(buffer.data(), static_cast<std::streamsize>(read));
    libzip().fclose(entry);
    if (read < 0 || !out) fail("cannot extract " + name + " from the FMU " + path);
  }
}

std::string read_text(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

/// The archives opened so far, by canonical path and modification time; kept until the
/// process exits, when their folders are removed.
struct ArchiveCache {
  std::mutex mutex;
  std::map<std::string, std::shared_ptr<const FmuArchive>> archives;
};
ArchiveCache& cache() {
  static ArchiveCache instance;
  return instance;
}

}  // namespace

FmuArchive::FmuArchive(std::string path, std::string folder)
    : path_(std::move(path)), folder_(std::move(folder)) {}

FmuArchive::~FmuArchive() {
  for (auto& library : libraries_) library.reset();
  std::error_code ignored;
  fs::remove_all(folder_, ignored);
}

std::shared_ptr<const FmuArchive> FmuArchive::open(const std::string& path) {
  std::error_code error;
  const fs::file_status status = fs::status(path, error);
  if (error || !fs::exists(status)) fail("cannot find the FMU " + path);
  if (fs::is_directory(status)) fail("the FMU " + path + " is a directory, not an .fmu file");
  const std::string canonical = fs::canonical(path).string();
  struct stat info {};
  ::stat(canonical.c_str(), &info);
  const std::string key = canonical + "@" + std::to_string(info.st_mtim.tv_sec) + "." +
                          std::to_string(info.st_mtim.tv_nsec) + "#" + std::to_string(info.st_size);
  ArchiveCache& archives = cache();
  std::lock_guard lock(archives.mutex);
  if (const auto found = archives.archives.find(key); found != archives.archives.end())
    return found->second;
  // Owned from the start, so that a failure below removes the folder.
  std::shared_ptr<FmuArchive> archive(new FmuArchive(path, make_private_folder()));
  extract(path, archive->folder_);
  const fs::path description = fs::path(archive->folder_) / "modelDescription.xml";
  if (!fs::is_regular_file(description))
    fail("not an FMU: " + path + " has no modelDescription.xml");
  try {
    archive->model_ = parse_model_description(read_text(description));
  } catch (const std::runtime_error& e) {
    fail("the FMU " + path + ": " + e.what());
  }
  archives.archives.emplace(key, archive);
  return archive;
}

std::string FmuArchive::resource_location() const {
  const std::string resources = folder_ + "/resources/";
  if (model_.fmi_version == 3) return resources;
  // A URI: every byte but the unreserved ones and '/' percent-encoded (RFC 3986).
  std::string uri = "file://";
  static const char kHex[] = "0123456789ABCDEF";
  for (const unsigned char ch : resources) {
    if (std::isalnum(ch) || ch == '/' || ch == '-' || ch == '.' || ch == '_' || ch == '~') {
      uri += static_cast<char>(ch);
    } else {
      uri += '%';
      uri += kHex[ch >> 4];
      uri += kHex[ch & 15];
    }
  }
  return uri;
}

std::shared_ptr<const FmuLibrary> FmuArchive::library(const std::string& identifier) const {
  const int slot = identifier == model_.co_simulation_identifier ? 0 : 1;
  ArchiveCache& archives = cache();
  std::lock_guard lock(archives.mutex);
  if (libraries_[slot] && library_identifiers_[slot] == identifier) return libraries_[slot];
  const std::string platform = platform_folder(model_.fmi_version);
  const fs::path binaries = fs::path(folder_) / "binaries";
  const fs::path file = binaries / platform / (identifier + ".so");
  if (!fs::is_regular_file(file)) {
    std::vector<std::string> platforms;
    std::error_code ignored;
    if (fs::is_directory(binaries, ignored))
      for (const auto& entry : fs::directory_iterator(binaries, ignored))
        if (entry.is_directory()) platforms.push_back(entry.path().filename().string());
    std::string has;
    for (const auto& name : platforms) has += (has.empty() ? "" : ", ") + name;
    fail("the FMU " + path_ + " has no binary for this platform (binaries/" + platform + "/" +
         identifier + ".so); it has " +
         (has.empty() ? "no binaries at all" : "binaries for " + has));
  }
  libraries_[slot] = std::make_shared<const FmuLibrary>(file.string());
  library_identifiers_[slot] = identifier;
  return libraries_[slot];
}

}  // namespace tandem::fmu
