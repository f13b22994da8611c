#include "tests/support/fmu_host.hpp"

#include <dlfcn.h>

#include <cstdarg>
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace fbc::testing {

namespace {

std::uint32_t get(const std::string& b, std::size_t at, int bytes) {
  if (at + static_cast<std::size_t>(bytes) > b.size()) throw std::runtime_error("zip: truncated");
  std::uint32_t v = 0;
  for (int k = bytes - 1; k >= 0; --k) v = (v << 8) | static_cast<unsigned char>(b[at + static_cast<std::size_t>(k)]);
  return v;
}

std::uint32_t zip_crc(std::string_view data) {
  std::uint32_t c = 0xFFFFFFFFu;
  for (const char ch : data) {
    c ^= static_cast<unsigned char>(ch);
    for (int k = 0; k < 8; ++k) c = c & 1 ? 0xEDB88320u ^ (c >> 1) : c >> 1;
  }
  return c ^ 0xFFFFFFFFu;
}

void logger(fmi2ComponentEnvironment env, fmi2String, fmi2Status status, fmi2String category, fmi2String message, ...) {
  char buf[2048];
  va_list ap;
  va_start(ap, message);
  std::vsnprintf(buf, sizeof buf, message, ap);
  va_end(ap);
  static_cast<FmuHost*>(env)->log.push_back(std::to_string(static_cast<int>(status)) + " " + category + ": " + buf);
}

}  // namespace

std::vector<std::pair<std::string, std::string>> read_stored_zip(const std::string& b) {
  std::vector<std::pair<std::string, std::string>> out;
  std::size_t at = 0;
  while (get(b, at, 4) == 0x04034b50) {
    if (get(b, at + 8, 2) != 0) throw std::runtime_error("zip: a compressed entry");
    const std::uint32_t crc = get(b, at + 14, 4), size = get(b, at + 18, 4);
    const std::size_t name_len = get(b, at + 26, 2), extra = get(b, at + 28, 2);
    std::string name = b.substr(at + 30, name_len);
    std::string data = b.substr(at + 30 + name_len + extra, size);
    if (zip_crc(data) != crc) throw std::runtime_error("zip: bad CRC of " + name);
    out.emplace_back(std::move(name), std::move(data));
    at += 30 + name_len + extra + size;
  }
  if (get(b, at, 4) != 0x02014b50) throw std::runtime_error("zip: no central directory after the entries");
  return out;
}

std::filesystem::path unpack_fmu(const std::string& fmu, const std::filesystem::path& dir) {
  std::ifstream in(fmu, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  for (const auto& [name, data] : read_stored_zip(s.str())) {
    const auto p = dir / name;
    std::filesystem::create_directories(p.parent_path());
    std::ofstream(p, std::ios::binary) << data;
  }
  return dir;
}

FmuHost::FmuHost(const std::filesystem::path& dir, const std::string& id) {
  const auto so = dir / "binaries" / "linux64" / (id + ".so");
  // RTLD_NODELETE: the FMU's statically linked libstdc++ keeps its exception-handling pool for the
  // life of the library, by design; unmapped at dlclose, LeakSanitizer would call it a leak.
  library = dlopen(so.c_str(), RTLD_NOW | RTLD_LOCAL | RTLD_NODELETE);
  if (!library) throw std::runtime_error(std::string("dlopen: ") + dlerror());
  const auto bind = [&](auto& fn, const char* name) {
    fn = reinterpret_cast<std::remove_reference_t<decltype(fn)>>(dlsym(library, name));
    if (!fn) throw std::runtime_error(std::string("the FMU has no ") + name);
  };
#define FBC_BIND(name) bind(name, #name);
  FBC_BIND(fmi2GetVersion) FBC_BIND(fmi2GetTypesPlatform) FBC_BIND(fmi2Instantiate) FBC_BIND(fmi2FreeInstance)
  FBC_BIND(fmi2SetupExperiment) FBC_BIND(fmi2EnterInitializationMode) FBC_BIND(fmi2ExitInitializationMode)
  FBC_BIND(fmi2Terminate) FBC_BIND(fmi2Reset) FBC_BIND(fmi2GetReal) FBC_BIND(fmi2GetInteger) FBC_BIND(fmi2GetBoolean)
  FBC_BIND(fmi2SetReal) FBC_BIND(fmi2SetInteger) FBC_BIND(fmi2SetBoolean) FBC_BIND(fmi2DoStep)
  FBC_BIND(fmi2GetFMUstate) FBC_BIND(fmi2SetFMUstate) FBC_BIND(fmi2FreeFMUstate)
#undef FBC_BIND
  callbacks.logger = logger;
  callbacks.componentEnvironment = this;
}

FmuHost::~FmuHost() {
  if (c) fmi2FreeInstance(c);
  if (library) dlclose(library);
}

bool FmuHost::instantiate(const std::filesystem::path& dir, const std::string& guid) {
  const std::string uri = "file://" + std::filesystem::absolute(dir / "resources").string();
  c = fmi2Instantiate("host", fmi2CoSimulation, guid.c_str(), uri.c_str(), &callbacks, fmi2False, fmi2False);
  return c != nullptr;
}

std::string FmuHost::model_attribute(const std::filesystem::path& dir, const std::string& name) {
  std::ifstream in(dir / "modelDescription.xml");
  std::ostringstream s;
  s << in.rdbuf();
  const std::string text = s.str(), key = " " + name + "=\"";
  const auto at = text.find(key);
  if (at == std::string::npos) return {};
  const auto begin = at + key.size();
  return text.substr(begin, text.find('"', begin) - begin);
}

}  // namespace fbc::testing
