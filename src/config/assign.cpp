// A value stored into its key's member (assign.hpp).
#include "assign.hpp"

#include <limits>
#include <type_traits>

#include "validate.hpp"
#include "value_text.hpp"
#include "where.hpp"

namespace granhydro::config {
namespace {

template <class T>
void store_integer(T* p, const KeyDef& d, const Value& v, const std::string& raw, const std::string& where) {
  const std::string head = full_name(d) + " = " + raw;
  if (v.kind != Value::Kind::integer) fail(where, wrong_type_message(d, v, raw));
  check_range(d, static_cast<double>(v.i), head, where);
  // The table's bounds keep values inside T; this guards a row whose bounds forgot to.
  if constexpr (std::is_unsigned_v<T>) {
    if (v.i < 0) fail(where, head + " is out of range: " + must_be(d));
  } else {
    if (v.i < std::numeric_limits<T>::min() || v.i > std::numeric_limits<T>::max())
      fail(where, head + " is out of range: " + must_be(d));
  }
  *p = static_cast<T>(v.i);
}

}  // namespace

std::string wrong_type_message(const KeyDef& d, const Value& v, const std::string& raw) {
  std::string why = " (got " + std::string(kind_words(v.kind)) + ")";
  const Type t = type_of(d);
  if (v.kind == Value::Kind::word && (t == Type::string || t == Type::choice))
    why = " (strings are written in quotes: " + toml_string(v.s) + ")";
  return full_name(d) + " = " + raw + ": " + must_be(d) + why;
}

void assign(const KeyDef& d, SimConfig& c, const Value& v, const std::string& raw, const std::string& where) {
  const std::string head = full_name(d) + " = " + raw;
  const bool is_text = v.kind == Value::Kind::string;
  const auto wrong_type = [&]() { fail(where, wrong_type_message(d, v, raw)); };
  std::visit(Overloaded{[&](int* p) { store_integer(p, d, v, raw, where); },
                        [&](long* p) { store_integer(p, d, v, raw, where); },
                        [&](std::uint64_t* p) { store_integer(p, d, v, raw, where); },
                        [&](double* p) {
                          // Integers are fine for a float key (Lx = 168).
                          if (v.kind == Value::Kind::integer) {
                            *p = static_cast<double>(v.i);
                          } else if (v.kind == Value::Kind::real) {
                            *p = v.d;
                          } else {
                            wrong_type();
                          }
                          check_range(d, *p, head, where);
                        },
                        [&](bool* p) {
                          if (v.kind != Value::Kind::boolean) wrong_type();
                          *p = v.b;
                        },
                        [&](std::string* p) {
                          if (!is_text) wrong_type();
                          if (v.s.empty()) fail(where, head + ": " + must_be(d));
                          *p = v.s;
                        },
                        [&](const ChoiceRef& r) {
                          if (!is_text) wrong_type();
                          for (const Choice& ch : *r.choices) {
                            if (v.s == ch.name) {
                              r.set(r.target, ch.value);
                              return;
                            }
                          }
                          fail(where, head + ": " + must_be(d));
                        }},
             d.field(c));
}

}  // namespace granhydro::config
