#include "util/Format.h"

#include <cstdio>
#include <cstdlib>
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

std::string formatExact(double v)
{
  if (v == 0.0)
    return "0";
  char buf[40];
  for (int precision = 1; precision <= 17; ++precision)
  {
    std::snprintf(buf, sizeof buf, "%.*g", precision, v);
    if (std::strtod(buf, nullptr) == v)
      break;
  }
  return buf;
}

} // namespace graspbox
