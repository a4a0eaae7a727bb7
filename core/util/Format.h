#pragma once
// Numbers in messages and reasons ("fits OCP 1 with ||b|| = 0.28 m").
#include <string>

namespace graspbox
{

/// v with at most `significantDigits` significant digits, in the stream's general format.
std::string formatNumber(double v, int significantDigits = 3);

} // namespace graspbox
