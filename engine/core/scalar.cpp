#include "core/scalar.hpp"

namespace brittle {

const NameTable<ScalarKind>& scalar_names() {
  static const NameTable<ScalarKind> table = {{ScalarKind::Float, "float"},
                                              {ScalarKind::Double, "double"},
                                              {ScalarKind::LongDouble, "long double"},
                                              {ScalarKind::Float128, "float128"},
                                              {ScalarKind::DoubleDouble, "double-double"}};
  return table;
}

const NameTable<RoundingMode>& rounding_names() {
  static const NameTable<RoundingMode> table = {{RoundingMode::Nearest, "nearest"}, {RoundingMode::Stochastic, "stochastic"}};
  return table;
}

const char* scalar_name(ScalarKind kind) { return name_of(scalar_names(), kind).c_str(); }

int mantissa_bits(ScalarKind kind) {
  return visit_scalar(kind, [](auto type) { return ScalarTraits<typename decltype(type)::type>::mantissa_bits; });
}

bool parse_scalar(const std::string& text, ScalarKind& kind) {
  const ScalarKind* named = value_named(scalar_names(), text);
  if (named) kind = *named;
  return named != nullptr;
}

}  // namespace brittle
