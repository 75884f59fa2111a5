#pragma once
// How a node adds up the terms of its force sum. The accumulator is a template parameter of the
// engine, so the choice costs nothing inside the bond loop.
#include "core/name_table.hpp"
#include "core/scalar.hpp"

namespace brittle {

enum class AccumulatorKind { Plain, Kahan };

// s += x, in the order the terms arrive.
template <class S> struct PlainSum {
  static constexpr AccumulatorKind kind = AccumulatorKind::Plain;
  S sum{0};
  void add(const S& x) { sum += x; }
  S value() const { return sum; }
};

// Compensated summation, Neumaier's variant of Kahan's: the low-order bits lost by each
// addition are collected in `comp` and added back once at the end. Compiled without
// -ffast-math, so the optimizer may not simplify (s - t) + x to zero; a test checks that.
template <class S> struct KahanSum {
  static constexpr AccumulatorKind kind = AccumulatorKind::Kahan;
  S sum{0};
  S comp{0};
  void add(const S& x) {
    const S t = sum + x;
    if (abs(sum) >= abs(x)) comp += (sum - t) + x;
    else comp += (x - t) + sum;
    sum = t;
  }
  S value() const { return sum + comp; }
};

// numerics.accumulator's names.
const NameTable<AccumulatorKind>& accumulator_names();
const char* accumulator_name(AccumulatorKind kind);
bool parse_accumulator(const std::string& text, AccumulatorKind& kind);

}  // namespace brittle
