#include "core/scalar.hpp"

namespace brittle {

const char* scalar_name(ScalarKind kind) {
  switch (kind) {
    case ScalarKind::Float: return "float";
    case ScalarKind::Double: return "double";
    case ScalarKind::LongDouble: return "long double";
    case ScalarKind::Float128: return "float128";
    case ScalarKind::DoubleDouble: return "double-double";
  }
  return "?";
}

int mantissa_bits(ScalarKind kind) {
  switch (kind) {
    case ScalarKind::Float: return ScalarTraits<float>::mantissa_bits;
    case ScalarKind::Double: return ScalarTraits<double>::mantissa_bits;
    case ScalarKind::LongDouble: return ScalarTraits<long double>::mantissa_bits;
    case ScalarKind::Float128: return ScalarTraits<float128>::mantissa_bits;
    case ScalarKind::DoubleDouble: return ScalarTraits<dd_real>::mantissa_bits;
  }
  return 0;
}

bool parse_scalar(const std::string& text, ScalarKind& kind) {
  if (text == "float") kind = ScalarKind::Float;
  else if (text == "double") kind = ScalarKind::Double;
  else if (text == "long double") kind = ScalarKind::LongDouble;
  else if (text == "float128") kind = ScalarKind::Float128;
  else if (text == "double-double") kind = ScalarKind::DoubleDouble;
  else return false;
  return true;
}

}  // namespace brittle
