#pragma once

namespace dpm {
class Catalog;
// Registers every built-in component: one line per kind in builtin.cpp, so nothing depends on static
// initialisation order or on the linker keeping self-registering objects.
void registerBuiltinComponents(Catalog& catalog);
}  // namespace dpm
