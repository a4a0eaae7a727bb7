#pragma once
// Numbers in messages and reasons ("fits OCP 1 with ||b|| = 0.28 m").
#include <string>

namespace graspbox
{

/// v with at most `significantDigits` significant digits, in the stream's general format.
std::string formatNumber(double v, int significantDigits = 3);

/// The shortest decimal ("%.Ng", N = 1..17) that reads back (strtod) as exactly `v`, for files that
/// must round-trip: formatExact(0.1 + 0.2) is "0.30000000000000004", formatExact(0.5) is "0.5".
/// `v` must be finite (callers check; inf and nan come out as "inf" and "nan").
std::string formatExact(double v);

} // namespace graspbox
