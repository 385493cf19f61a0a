// Questions asked of the key table (key_table.hpp): which row, which type, which member.
#include "key_table.hpp"

namespace granhydro::config {

// The accessors are written once, for SimConfig&; every caller of this function only reads
// through the result, so casting const away is safe.
FieldRef field_of(const KeyDef& d, const SimConfig& c) { return d.field(const_cast<SimConfig&>(c)); }

std::string full_name(const KeyDef& d) { return std::string(d.section) + "." + d.key; }

Type type_of(const KeyDef& d) {
  static const SimConfig defaults{};
  return std::visit(Overloaded{[](int*) { return Type::integer; }, [](long*) { return Type::integer; },
                               [](std::uint64_t*) { return Type::integer; }, [](double*) { return Type::real; },
                               [](bool*) { return Type::boolean; }, [](std::string*) { return Type::string; },
                               [](const ChoiceRef&) { return Type::choice; }},
                    field_of(d, defaults));
}

const Choices* choices_of(const KeyDef& d) {
  static const SimConfig defaults{};
  const FieldRef f = field_of(d, defaults);
  const ChoiceRef* r = std::get_if<ChoiceRef>(&f);
  return r ? r->choices : nullptr;
}

double number_of(const KeyDef& d, const SimConfig& c) {
  return std::visit(
      Overloaded{[](int* p) { return double(*p); }, [](long* p) { return double(*p); },
                 [](std::uint64_t* p) { return double(*p); }, [](double* p) { return *p; }, [](auto) { return 0.0; }},
      field_of(d, c));
}

const SectionDef* find_section(std::string_view name) {
  for (const SectionDef& s : sections())
    if (name == s.name) return &s;
  return nullptr;
}

const KeyDef* find_key(std::string_view section, std::string_view key) {
  for (const KeyDef& d : key_table())
    if (section == d.section && key == d.key) return &d;
  return nullptr;
}

const KeyDef* find_key(std::string_view full) {
  const auto dot = full.find('.');
  if (dot == std::string_view::npos) return nullptr;
  return find_key(full.substr(0, dot), full.substr(dot + 1));
}

std::vector<std::string> section_names() {
  std::vector<std::string> v;
  for (const SectionDef& s : sections()) v.push_back(s.name);
  return v;
}

std::vector<std::string> keys_of(std::string_view section) {
  std::vector<std::string> v;
  for (const KeyDef& d : key_table())
    if (section == d.section) v.push_back(d.key);
  return v;
}

}  // namespace granhydro::config
