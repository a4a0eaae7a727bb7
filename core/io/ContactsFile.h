#pragma once
// The contacts file: a closure problem (contacts + ClosureParameters) as JSON, and the closure
// report as JSON. Format and defaults: docs/closure.md.
#include "closure/ClosureTest.h"
#include "closure/Contact.h"
#include "closure/WrenchSpace.h"

#include <string>
#include <vector>

namespace graspbox
{

struct ContactsProblem
{
  std::vector<Contact> contacts;
  ClosureParameters params;
};

/// Reads a contacts file. Throws LoadError(path, fault) when the file is missing or unreadable,
/// the JSON is malformed, a key is unknown or has the wrong type, or a value is out of range
/// (mu, f_max, alpha > 0; k in [3, 64]; rho, mass >= 0; finite numbers; non-zero normals; at least
/// one contact), or the text is over the JSON limits of io/InputLimits.h (size, nesting depth,
/// values, InputLimits::maxListItems contacts).
ContactsProblem loadContactsFile(const std::string& path);

/// As loadContactsFile, from JSON text; source names it in the LoadError.
ContactsProblem parseContactsJson(const std::string& text, const std::string& source = "<json>");

/// The problem as JSON in the contacts-file format (every key written), indented by 2.
std::string contactsProblemToJson(const ContactsProblem& problem);

/// The report as JSON: closed, force_closure, holds, epsilon, hold_margin, final_test, rho,
/// hull_facets, combination_hull_facets, reason, ellipsoid {value, f, ok, rcond, sphere_value,
/// reason} and, when withTiming, timing_ms {ellipsoid, union_hull, hold, total}. Keys in this
/// order; the same report gives the same text.
std::string closureReportToJson(const ClosureReport& report, bool withTiming);

} // namespace graspbox
