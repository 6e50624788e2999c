// EosRegistry: the names `materials.N.eos.type` may take and the factory of each model. A central
// table rather than self-registration, which a static library would drop as unreferenced.
#include <algorithm>

#include "sph/eos/Eos.hpp"

namespace sph {

// The factories, one per file src/eos/<Name>Eos.cpp.
EquationOfStateModelPtr makeIdealGasEos(const ParamNode& eos, const EosContext& context);
EquationOfStateModelPtr makeMorrisEos(const ParamNode& eos, const EosContext& context);
EquationOfStateModelPtr makeTaitEos(const ParamNode& eos, const EosContext& context);
EquationOfStateModelPtr makeTillotsonEos(const ParamNode& eos, const EosContext& context);

namespace {

struct EosEntry {
  const char* name;
  EquationOfStateModelPtr (*make)(const ParamNode&, const EosContext&);
};

const std::vector<EosEntry>& table() {
  static const std::vector<EosEntry> entries = {
      {"ideal_gas", makeIdealGasEos},
      {"morris", makeMorrisEos},
      {"tait", makeTaitEos},
      {"tillotson", makeTillotsonEos},
  };
  return entries;
}

}  // namespace

std::vector<std::string> equationOfStateNames() {
  std::vector<std::string> names;
  for (const auto& e : table()) names.emplace_back(e.name);
  return names;
}

EquationOfStateModelPtr makeEquationOfState(const ParamNode& eos, const EosContext& context) {
  const std::string type = eos.choice("type", equationOfStateNames());
  const auto entry = std::find_if(table().begin(), table().end(), [&](const EosEntry& e) { return type == e.name; });
  return entry->make(eos, context);
}

}  // namespace sph
