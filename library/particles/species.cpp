#include "particles/species.hpp"

#include "core/diagnostics.hpp"

namespace dpm {
namespace {

double inverseOfSum(double termA, double termB, const Species& a, const Species& b, const SourceLocation& where,
                    const std::string& law) {
  for (const Species* s : {&a, &b})
    if (!s->rigid && s->youngsModulus <= 0)
      throw CaseError(where, "the " + law + " law needs 'youngs_modulus' of species '" + s->name + "' (or 'rigid: true')");
  if (termA + termB <= 0) throw CaseError(where, "the " + law + " law cannot act between two rigid species");
  return 1 / (termA + termB);
}

}  // namespace

double effectiveModulus(const Species& a, const Species& b, const SourceLocation& where, const std::string& law) {
  return inverseOfSum(a.complianceTerm(), b.complianceTerm(), a, b, where, law);
}

double effectiveShearModulus(const Species& a, const Species& b, const SourceLocation& where, const std::string& law) {
  return inverseOfSum(a.shearComplianceTerm(), b.shearComplianceTerm(), a, b, where, law);
}

}  // namespace dpm
