#include "util/Format.h"

#include <sstream>

namespace graspbox
{

std::string formatNumber(double v, int significantDigits)
{
  std::ostringstream s;
  s.precision(significantDigits);
  s << v;
  return s.str();
}

} // namespace graspbox
