// An FMI 2.0 co-simulation host for the tests, written from the standard's text: it unpacks an FMU
// (ZIP, stored entries, as fbchart writes them), loads its binary with dlopen and calls it through
// the C functions alone (runtime/fmi/fmi2.h's declarations, resolved by name with dlsym).
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "runtime/fmi/fmi2.h"

namespace fbc::testing {

// The entries of a ZIP archive of stored files: (name, contents). Throws std::runtime_error on
// anything else (a compressed entry, a bad signature or CRC).
std::vector<std::pair<std::string, std::string>> read_stored_zip(const std::string& bytes);

// Unpacks `fmu` into `dir` (created), returns dir.
std::filesystem::path unpack_fmu(const std::string& fmu, const std::filesystem::path& dir);

struct FmuHost {
  void* library = nullptr;
  fmi2Component c = nullptr;
  std::vector<std::string> log;  // "status category: message", from the logger callback
#define FBC_FMI_FN(name) decltype(&::name) name = nullptr;
  FBC_FMI_FN(fmi2GetVersion) FBC_FMI_FN(fmi2GetTypesPlatform) FBC_FMI_FN(fmi2Instantiate) FBC_FMI_FN(fmi2FreeInstance)
  FBC_FMI_FN(fmi2SetupExperiment) FBC_FMI_FN(fmi2EnterInitializationMode) FBC_FMI_FN(fmi2ExitInitializationMode)
  FBC_FMI_FN(fmi2Terminate) FBC_FMI_FN(fmi2Reset) FBC_FMI_FN(fmi2GetReal) FBC_FMI_FN(fmi2GetInteger)
  FBC_FMI_FN(fmi2GetBoolean) FBC_FMI_FN(fmi2SetReal) FBC_FMI_FN(fmi2SetInteger) FBC_FMI_FN(fmi2SetBoolean)
  FBC_FMI_FN(fmi2DoStep) FBC_FMI_FN(fmi2GetFMUstate) FBC_FMI_FN(fmi2SetFMUstate) FBC_FMI_FN(fmi2FreeFMUstate)
#undef FBC_FMI_FN
  fmi2CallbackFunctions callbacks{};

  // Loads dir/binaries/linux64/<id>.so. Throws std::runtime_error if it cannot, or lacks a function.
  FmuHost(const std::filesystem::path& dir, const std::string& model_identifier);
  ~FmuHost();
  FmuHost(const FmuHost&) = delete;
  FmuHost& operator=(const FmuHost&) = delete;

  // fmi2Instantiate with resources at dir/resources; false (and the logger's messages) if it fails.
  bool instantiate(const std::filesystem::path& dir, const std::string& guid);
  // Reads an attribute of modelDescription.xml's root (guid), by plain text search.
  static std::string model_attribute(const std::filesystem::path& dir, const std::string& name);
};

}  // namespace fbc::testing
