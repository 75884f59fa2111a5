#include "core/summation.hpp"

namespace brittle {

const NameTable<AccumulatorKind>& accumulator_names() {
  static const NameTable<AccumulatorKind> table = {{AccumulatorKind::Plain, "plain"}, {AccumulatorKind::Kahan, "kahan"}};
  return table;
}

const char* accumulator_name(AccumulatorKind kind) { return name_of(accumulator_names(), kind).c_str(); }

bool parse_accumulator(const std::string& text, AccumulatorKind& kind) {
  const AccumulatorKind* named = value_named(accumulator_names(), text);
  if (named) kind = *named;
  return named != nullptr;
}

}  // namespace brittle
