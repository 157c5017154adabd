#pragma once

#include <initializer_list>
#include <string>

namespace microdex {

/// `value` in the shortest form that reads back exactly ("45", "0.1", "1e-09", "1e+05"),
/// for messages and CSV fields. Numbers with a chosen precision go through `fmt::format`
/// ("{:.3f}"), whose printf-style specifications print as printf does.
std::string NumberText(double value);

/// `values` as "[a, b, c]", each as NumberText prints it.
std::string NumberListText(std::initializer_list<double> values);

}  // namespace microdex
