// The binary of an FMU fbchart exports (fbchart export --to fmu): the FMI 2.0 co-simulation
// functions over fbchart's engine, linked into libfbchart_fmu.so with the C++ runtime inside it.
// The chart travels in the FMU's resources/ folder and is loaded, checked against the GUID and
// compiled at fmi2Instantiate; doStep runs whole base-clock ticks, as `fbchart run` does.
// Nothing here throws across the C interface: every entry catches and returns fmi2Error.
#include <cmath>
#include <cstdarg>
#include <filesystem>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "engine/compiler.hpp"
#include "engine/loader.hpp"
#include "engine/text.hpp"
#include "engine/types.hpp"
#include "runtime/fmi/fmi2.h"
#include "runtime/fmi/fmu_model.hpp"

namespace fbc::fmi {
namespace {

enum class Phase { Instantiated, Initializing, Stepping, Terminated, Failed };

struct Instance {
  std::string name;
  fmi2CallbackFunctions callbacks{};
  bool logging = false;
  std::string resources;  // a folder, ending in '/'
  std::shared_ptr<const CompiledChart> chart;
  std::unique_ptr<Context> ctx;
  std::vector<FmuVariable> vars;
  std::vector<std::string> locals;
  Phase phase = Phase::Instantiated;
  double start_s = 0;
  double base_s = 0;
  std::int64_t ticks = 0;  // run since the start
  std::string last_string;

  void log(fmi2Status status, const char* category, const std::string& message) const {
    if (!callbacks.logger) return;
    if (!logging && status == fmi2OK) return;
    // The message is a format string to the host: a '%' in it would be read as a conversion.
    callbacks.logger(callbacks.componentEnvironment, name.c_str(), status, category, "%s", message.c_str());
  }
  fmi2Status error(const std::string& message) const {
    log(fmi2Error, "logStatusError", message);
    return fmi2Error;
  }
  double time() const { return start_s + static_cast<double>(ticks) * base_s; }
};

struct FmuState {
  Context::Snapshot snapshot;
  std::int64_t ticks = 0;
};

// file:///a/b%20c/ or file:/a/b -> /a/b c/ (RFC 3986 percent-decoding); empty if not a file URI.
std::string local_folder(const char* uri) {
  std::string u = uri ? uri : "";
  if (u.rfind("file://", 0) == 0) u = u.substr(7);
  else if (u.rfind("file:", 0) == 0) u = u.substr(5);
  else return {};
  if (!u.empty() && u[0] != '/') {  // file://host/path: only the local host
    const auto slash = u.find('/');
    if (slash == std::string::npos || u.substr(0, slash) != "localhost") return {};
    u = u.substr(slash);
  }
  std::string out;
  for (std::size_t k = 0; k < u.size(); ++k) {
    if (u[k] == '%' && k + 2 < u.size() && std::isxdigit(static_cast<unsigned char>(u[k + 1])) &&
        std::isxdigit(static_cast<unsigned char>(u[k + 2]))) {
      out += static_cast<char>(std::stoi(u.substr(k + 1, 2), nullptr, 16));
      k += 2;
    } else {
      out += u[k];
    }
  }
  if (out.empty() || out.back() != '/') out += '/';
  return out;
}

// Loads the chart from resources/, checks the GUID, compiles it and makes the context.
bool load(Instance& in, const char* guid) {
  const std::string listing = read_file(in.resources + kTopChartFile).value_or("");
  if (listing.empty()) {
    in.error(fmt::format("resources/{} is missing: this is no FMU fbchart wrote, or its resources are not at '{}'",
                         kTopChartFile, in.resources));
    return false;
  }
  std::istringstream lines(listing);
  std::string top;
  std::getline(lines, top);
  for (std::string l; std::getline(lines, l);)
    if (!l.empty()) in.locals.push_back(l);
  Diagnostics d;
  const auto doc = load_chart_file(in.resources + top, d);
  std::shared_ptr<const CompiledChart> c = doc ? compile(*doc, CompileOptions{}, d) : nullptr;
  for (const auto& m : d.all())
    if (m.severity == Severity::Error) in.log(fmi2Error, "logStatusError", m.str());
  if (!c) return false;
  std::vector<std::pair<std::string, std::string>> files;
  const std::filesystem::path root = std::filesystem::absolute(in.resources).lexically_normal();
  std::vector<std::string> read;
  chart_files_of(*doc, read);
  for (const std::string& f : read) {
    const auto rel = std::filesystem::absolute(f).lexically_normal().lexically_relative(root);
    files.emplace_back(rel.generic_string(), read_file(f).value_or(""));
  }
  const std::string own = fmu_guid(files);
  if (!guid || own != guid) {
    in.error(fmt::format("GUID {} is not this FMU's: its chart in resources/ gives {} (the chart was changed after "
                         "the export, or modelDescription.xml is another FMU's)",
                         guid ? guid : "(none)", own));
    return false;
  }
  in.chart = c;
  in.base_s = static_cast<double>(c->base_clock_ns) * 1e-9;
  in.ctx = std::make_unique<Context>(c);
  in.vars = fmu_variables(*in.ctx, in.locals, nullptr);
  return true;
}

Instance* as_instance(fmi2Component c) { return static_cast<Instance*>(c); }

const FmuVariable* variable(const Instance& in, fmi2ValueReference vr) {
  return vr >= 1 && vr <= in.vars.size() ? &in.vars[vr - 1] : nullptr;
}

template <class F>
fmi2Status guarded(fmi2Component c, const char* what, F&& f) {
  Instance* in = as_instance(c);
  if (!in) return fmi2Error;
  try {
    return f(*in);
  } catch (const std::exception& e) {
    return in->error(fmt::format("{}: {}", what, e.what()));
  } catch (...) {
    return in->error(fmt::format("{}: an unknown failure", what));
  }
}

// Reads: any variable, any time after instantiation.
template <class T, class Conv>
fmi2Status get_values(fmi2Component c, const fmi2ValueReference vr[], size_t n, T value[], FmiType want,
                      const char* fn, Conv conv) {
  return guarded(c, fn, [&](Instance& in) {
    if (n > 0 && (!vr || !value)) return in.error(fmt::format("{}: null array", fn));
    for (size_t k = 0; k < n; ++k) {
      const FmuVariable* v = variable(in, vr[k]);
      if (!v || v->type != want) return in.error(fmt::format("{}: value reference {} is no variable of that type", fn, vr[k]));
      value[k] = conv(in.ctx->read(v->slot));
    }
    return fmi2OK;
  });
}

// Writes: inputs at any time before termination, parameters as their variability allows.
template <class T>
fmi2Status set_values(fmi2Component c, const fmi2ValueReference vr[], size_t n, const T value[], FmiType want,
                      const char* fn) {
  return guarded(c, fn, [&](Instance& in) {
    if (in.phase == Phase::Terminated || in.phase == Phase::Failed)
      return in.error(fmt::format("{}: the FMU is terminated or failed", fn));
    if (n > 0 && (!vr || !value)) return in.error(fmt::format("{}: null array", fn));
    for (size_t k = 0; k < n; ++k) {
      const FmuVariable* v = variable(in, vr[k]);
      if (!v || v->type != want) return in.error(fmt::format("{}: value reference {} is no variable of that type", fn, vr[k]));
      if (std::string_view(v->causality) == "output" || std::string_view(v->causality) == "local")
        return in.error(fmt::format("{}: {} is an {}: it cannot be set", fn, v->name, v->causality));
      const double x = static_cast<double>(value[k]);
      if (want == FmiType::Real && !std::isfinite(x))
        return in.error(fmt::format("{}: {} = {}: a chart takes finite values only", fn, v->name, x));
      if (want == FmiType::Integer) {
        const double lo = type_min(v->slot.type), hi = type_max(v->slot.type);
        if (x < lo || x > hi)
          return in.error(fmt::format("{}: {} = {} is outside {}'s range {} ... {}", fn, v->name, value[k],
                                      type_name(v->slot.type), lo, hi));
      }
      if (v->param >= 0) in.ctx->set_param(in.chart->params[static_cast<std::size_t>(v->param)], x);
      else in.ctx->write(v->slot, x);
    }
    return fmi2OK;
  });
}

}  // namespace
}  // namespace fbc::fmi

using fbc::fmi::Instance;
using fbc::fmi::Phase;

extern "C" {

const char* fmi2GetTypesPlatform(void) { return "default"; }
const char* fmi2GetVersion(void) { return "2.0"; }

fmi2Status fmi2SetDebugLogging(fmi2Component c, fmi2Boolean loggingOn, size_t, const fmi2String[]) {
  return fbc::fmi::guarded(c, "fmi2SetDebugLogging", [&](Instance& in) {
    in.logging = loggingOn != fmi2False;
    return fmi2OK;
  });
}

fmi2Component fmi2Instantiate(fmi2String instanceName, fmi2Type fmuType, fmi2String fmuGUID,
                              fmi2String fmuResourceLocation, const fmi2CallbackFunctions* functions,
                              fmi2Boolean, fmi2Boolean loggingOn) {
  try {
    auto in = std::make_unique<Instance>();
    in->name = instanceName ? instanceName : "";
    if (functions) in->callbacks = *functions;
    in->logging = loggingOn != fmi2False;
    if (fmuType != fmi2CoSimulation) {
      in->error("this FMU is for co-simulation only (fmi2CoSimulation), not model exchange");
      return nullptr;
    }
    if (in->name.empty()) {
      in->error("fmi2Instantiate: instanceName is empty");
      return nullptr;
    }
    in->resources = fbc::fmi::local_folder(fmuResourceLocation);
    if (in->resources.empty()) {
      in->error(fmt::format("fmuResourceLocation '{}' is no local file URI (file:///...)",
                            fmuResourceLocation ? fmuResourceLocation : "(null)"));
      return nullptr;
    }
    if (!fbc::fmi::load(*in, fmuGUID)) return nullptr;
    in->log(fmi2OK, "logAll", fmt::format("chart '{}' loaded from {}", in->chart->name, in->resources));
    return in.release();
  } catch (...) {
    return nullptr;
  }
}

void fmi2FreeInstance(fmi2Component c) { delete fbc::fmi::as_instance(c); }

fmi2Status fmi2SetupExperiment(fmi2Component c, fmi2Boolean, fmi2Real, fmi2Real startTime, fmi2Boolean, fmi2Real) {
  return fbc::fmi::guarded(c, "fmi2SetupExperiment", [&](Instance& in) {
    if (in.phase != Phase::Instantiated) return in.error("fmi2SetupExperiment: only right after fmi2Instantiate or fmi2Reset");
    if (!std::isfinite(startTime)) return in.error("fmi2SetupExperiment: startTime is not finite");
    in.start_s = startTime;
    return fmi2OK;
  });
}

fmi2Status fmi2EnterInitializationMode(fmi2Component c) {
  return fbc::fmi::guarded(c, "fmi2EnterInitializationMode", [&](Instance& in) {
    if (in.phase != Phase::Instantiated) return in.error("fmi2EnterInitializationMode: not after instantiation or reset");
    in.phase = Phase::Initializing;
    return fmi2OK;
  });
}

fmi2Status fmi2ExitInitializationMode(fmi2Component c) {
  return fbc::fmi::guarded(c, "fmi2ExitInitializationMode", [&](Instance& in) {
    if (in.phase != Phase::Initializing) return in.error("fmi2ExitInitializationMode: not in initialization mode");
    in.phase = Phase::Stepping;
    return fmi2OK;
  });
}

fmi2Status fmi2Terminate(fmi2Component c) {
  return fbc::fmi::guarded(c, "fmi2Terminate", [&](Instance& in) {
    if (in.phase != Phase::Stepping) return in.error("fmi2Terminate: the FMU is not stepping");
    in.phase = Phase::Terminated;
    return fmi2OK;
  });
}

fmi2Status fmi2Reset(fmi2Component c) {
  return fbc::fmi::guarded(c, "fmi2Reset", [&](Instance& in) {
    // As after fmi2Instantiate: a fresh context of the same compiled chart, its parameters the chart's.
    in.ctx = std::make_unique<fbc::Context>(in.chart);
    in.ticks = 0;
    in.start_s = 0;
    in.phase = Phase::Instantiated;
    return fmi2OK;
  });
}

fmi2Status fmi2GetReal(fmi2Component c, const fmi2ValueReference vr[], size_t nvr, fmi2Real value[]) {
  return fbc::fmi::get_values(c, vr, nvr, value, fbc::fmi::FmiType::Real, "fmi2GetReal", [](double x) { return x; });
}
fmi2Status fmi2GetInteger(fmi2Component c, const fmi2ValueReference vr[], size_t nvr, fmi2Integer value[]) {
  return fbc::fmi::get_values(c, vr, nvr, value, fbc::fmi::FmiType::Integer, "fmi2GetInteger",
                              [](double x) { return static_cast<fmi2Integer>(x); });
}
fmi2Status fmi2GetBoolean(fmi2Component c, const fmi2ValueReference vr[], size_t nvr, fmi2Boolean value[]) {
  return fbc::fmi::get_values(c, vr, nvr, value, fbc::fmi::FmiType::Boolean, "fmi2GetBoolean",
                              [](double x) { return x != 0 ? fmi2True : fmi2False; });
}
fmi2Status fmi2GetString(fmi2Component c, const fmi2ValueReference[], size_t nvr, fmi2String[]) {
  return fbc::fmi::guarded(c, "fmi2GetString", [&](Instance& in) {
    return nvr == 0 ? fmi2OK : in.error("fmi2GetString: the FMU has no String variables");
  });
}
fmi2Status fmi2SetReal(fmi2Component c, const fmi2ValueReference vr[], size_t nvr, const fmi2Real value[]) {
  return fbc::fmi::set_values(c, vr, nvr, value, fbc::fmi::FmiType::Real, "fmi2SetReal");
}
fmi2Status fmi2SetInteger(fmi2Component c, const fmi2ValueReference vr[], size_t nvr, const fmi2Integer value[]) {
  return fbc::fmi::set_values(c, vr, nvr, value, fbc::fmi::FmiType::Integer, "fmi2SetInteger");
}
fmi2Status fmi2SetBoolean(fmi2Component c, const fmi2ValueReference vr[], size_t nvr, const fmi2Boolean value[]) {
  return fbc::fmi::guarded(c, "fmi2SetBoolean", [&](Instance& in) {
    std::vector<int> bits(nvr);
    for (size_t k = 0; k < nvr && value; ++k) bits[k] = value[k] != fmi2False ? 1 : 0;
    if (nvr > 0 && !value) return in.error("fmi2SetBoolean: null array");
    return fbc::fmi::set_values(c, vr, nvr, bits.data(), fbc::fmi::FmiType::Boolean, "fmi2SetBoolean");
  });
}
fmi2Status fmi2SetString(fmi2Component c, const fmi2ValueReference[], size_t nvr, const fmi2String[]) {
  return fbc::fmi::guarded(c, "fmi2SetString", [&](Instance& in) {
    return nvr == 0 ? fmi2OK : in.error("fmi2SetString: the FMU has no String variables");
  });
}

fmi2Status fmi2GetFMUstate(fmi2Component c, fmi2FMUstate* state) {
  return fbc::fmi::guarded(c, "fmi2GetFMUstate", [&](Instance& in) {
    if (!state) return in.error("fmi2GetFMUstate: null pointer");
    auto* s = static_cast<fbc::fmi::FmuState*>(*state);
    if (!s) s = new fbc::fmi::FmuState();
    s->snapshot = in.ctx->snapshot();
    s->ticks = in.ticks;
    *state = s;
    return fmi2OK;
  });
}
fmi2Status fmi2SetFMUstate(fmi2Component c, fmi2FMUstate state) {
  return fbc::fmi::guarded(c, "fmi2SetFMUstate", [&](Instance& in) {
    if (!state) return in.error("fmi2SetFMUstate: null state");
    const auto* s = static_cast<const fbc::fmi::FmuState*>(state);
    in.ctx->restore(s->snapshot);
    in.ticks = s->ticks;
    return fmi2OK;
  });
}
fmi2Status fmi2FreeFMUstate(fmi2Component c, fmi2FMUstate* state) {
  return fbc::fmi::guarded(c, "fmi2FreeFMUstate", [&](Instance&) {
    if (state) {
      delete static_cast<fbc::fmi::FmuState*>(*state);
      *state = nullptr;
    }
    return fmi2OK;
  });
}
fmi2Status fmi2SerializedFMUstateSize(fmi2Component c, fmi2FMUstate, size_t*) {
  return fbc::fmi::guarded(c, "fmi2SerializedFMUstateSize", [&](Instance& in) {
    return in.error("the FMU state cannot be serialized (canSerializeFMUstate is false)");
  });
}
fmi2Status fmi2SerializeFMUstate(fmi2Component c, fmi2FMUstate, fmi2Byte[], size_t) {
  return fmi2SerializedFMUstateSize(c, nullptr, nullptr);
}
fmi2Status fmi2DeSerializeFMUstate(fmi2Component c, const fmi2Byte[], size_t, fmi2FMUstate*) {
  return fmi2SerializedFMUstateSize(c, nullptr, nullptr);
}
fmi2Status fmi2GetDirectionalDerivative(fmi2Component c, const fmi2ValueReference[], size_t, const fmi2ValueReference[],
                                        size_t, const fmi2Real[], fmi2Real[]) {
  return fbc::fmi::guarded(c, "fmi2GetDirectionalDerivative", [&](Instance& in) {
    return in.error("the FMU gives no directional derivatives (providesDirectionalDerivative is false)");
  });
}
fmi2Status fmi2SetRealInputDerivatives(fmi2Component c, const fmi2ValueReference[], size_t, const fmi2Integer[],
                                       const fmi2Real[]) {
  return fbc::fmi::guarded(c, "fmi2SetRealInputDerivatives", [&](Instance& in) {
    return in.error("the FMU takes no input derivatives (maxOutputDerivativeOrder is 0): its inputs are sampled");
  });
}
fmi2Status fmi2GetRealOutputDerivatives(fmi2Component c, const fmi2ValueReference[], size_t, const fmi2Integer[],
                                        fmi2Real[]) {
  return fbc::fmi::guarded(c, "fmi2GetRealOutputDerivatives", [&](Instance& in) {
    return in.error("the FMU gives no output derivatives (maxOutputDerivativeOrder is 0)");
  });
}

fmi2Status fmi2DoStep(fmi2Component c, fmi2Real t, fmi2Real h, fmi2Boolean) {
  return fbc::fmi::guarded(c, "fmi2DoStep", [&](Instance& in) {
    if (in.phase != Phase::Stepping) return in.error("fmi2DoStep: not after fmi2ExitInitializationMode, or terminated");
    const double now = in.time();
    if (!std::isfinite(t) || std::fabs(t - now) > 1e-9 * std::max(1.0, std::fabs(now)))
      return in.error(fmt::format("fmi2DoStep: currentCommunicationPoint {} is not the FMU's time {}", t, now));
    const double n = std::round(h / in.base_s);
    if (!std::isfinite(h) || h <= 0 || n < 1 || std::fabs(n * in.base_s - h) > 1e-9 * std::max(in.base_s, h))
      return in.error(fmt::format("fmi2DoStep: step {} s is not a whole number of the chart's base clock {} s "
                                  "(canHandleVariableCommunicationStepSize is false: the step is a fixed multiple)",
                                  h, in.base_s));
    in.ctx->run_ticks(static_cast<std::int64_t>(n));
    in.ticks += static_cast<std::int64_t>(n);
    return fmi2OK;
  });
}

fmi2Status fmi2CancelStep(fmi2Component c) {
  return fbc::fmi::guarded(c, "fmi2CancelStep", [&](Instance& in) {
    return in.error("fmi2CancelStep: doStep returns when done, never fmi2Pending");
  });
}
fmi2Status fmi2GetStatus(fmi2Component c, const fmi2StatusKind, fmi2Status*) {
  return fbc::fmi::guarded(c, "fmi2GetStatus", [&](Instance&) { return fmi2Discard; });
}
fmi2Status fmi2GetRealStatus(fmi2Component c, const fmi2StatusKind s, fmi2Real* value) {
  return fbc::fmi::guarded(c, "fmi2GetRealStatus", [&](Instance& in) {
    if (s != fmi2LastSuccessfulTime || !value) return fmi2Discard;
    *value = in.time();
    return fmi2OK;
  });
}
fmi2Status fmi2GetIntegerStatus(fmi2Component c, const fmi2StatusKind, fmi2Integer*) {
  return fbc::fmi::guarded(c, "fmi2GetIntegerStatus", [&](Instance&) { return fmi2Discard; });
}
fmi2Status fmi2GetBooleanStatus(fmi2Component c, const fmi2StatusKind s, fmi2Boolean* value) {
  return fbc::fmi::guarded(c, "fmi2GetBooleanStatus", [&](Instance& in) {
    if (s != fmi2Terminated || !value) return fmi2Discard;
    *value = in.phase == Phase::Terminated ? fmi2True : fmi2False;
    return fmi2OK;
  });
}
fmi2Status fmi2GetStringStatus(fmi2Component c, const fmi2StatusKind, fmi2String*) {
  return fbc::fmi::guarded(c, "fmi2GetStringStatus", [&](Instance&) { return fmi2Discard; });
}

}  // extern "C"
