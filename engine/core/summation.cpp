#include "core/summation.hpp"

namespace brittle {

const char* accumulator_name(AccumulatorKind kind) {
  return kind == AccumulatorKind::Plain ? "plain" : "kahan";
}

bool parse_accumulator(const std::string& text, AccumulatorKind& kind) {
  if (text == "plain") kind = AccumulatorKind::Plain;
  else if (text == "kahan") kind = AccumulatorKind::Kahan;
  else return false;
  return true;
}

}  // namespace brittle
