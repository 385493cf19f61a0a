// Validation in one place (validate.hpp), and the public validate().
#include "validate.hpp"

#include <cmath>
#include <limits>

#include "granhydro/config/config_file.hpp"
#include "granhydro/config/sweep_plan.hpp"
#include "problem_checks.hpp"
#include "value_text.hpp"

namespace granhydro::config {
namespace {

// Whether x satisfies a numeric bound (bounds on other keys are resolved by the caller).
bool satisfies(const Bound& b, bool lower, double x, double bound) {
  switch (b.kind) {
    case Bound::none: return true;
    case Bound::open: return lower ? x > bound : x < bound;
    case Bound::closed: return lower ? x >= bound : x <= bound;
  }
  return true;
}

// x against the numeric ends of d's range (not the ends set by other keys).
bool in_numeric_range(const KeyDef& d, double x) {
  return (d.lo.other || satisfies(d.lo, true, x, d.lo.value)) && (d.hi.other || satisfies(d.hi, false, x, d.hi.value));
}

const SetAt* setting_of(const KeyDef& d, const SetMap* set) {
  if (!set) return nullptr;
  const auto it = set->find(&d);
  return it == set->end() ? nullptr : &it->second;
}

// A key's value for a message: as written where it was set, else as to_toml writes it.
std::string shown(const KeyDef& d, const SimConfig& c, const SetMap* set) {
  const SetAt* s = setting_of(d, set);
  return s ? s->raw : format_value(d, c);
}

// The checks of one key that need no other key. The reader did them already for what it read;
// validate() needs them for configs built in code.
void check_own(const KeyDef& d, const SimConfig& c, const std::string& head, const std::string& where) {
  std::visit(Overloaded{[&](std::uint64_t* p) {
                          if (*p > std::uint64_t(std::numeric_limits<std::int64_t>::max()))
                            fail(where, head + " is out of range: " + must_be(d) + " (and a 64-bit signed integer)");
                        },
                        [&](std::string* p) {
                          if (p->empty()) fail(where, head + ": " + must_be(d));
                        },
                        [&](const ChoiceRef& r) {
                          const int v = r.get(r.target);
                          for (const Choice& ch : *r.choices)
                            if (ch.value == v) return;
                          fail(where, full_name(d) + " holds an invalid enum value (" + std::to_string(v) +
                                          "): " + must_be(d));
                        },
                        [](bool*) {}, [&](auto*) { check_range(d, number_of(d, c), head, where); }},
             field_of(d, c));
}

// One end of d's range that is another key's value, e.g. nu_cap < nu_max. The message is placed
// at whichever of the two keys was set last: that setting made the pair inconsistent.
void check_against_other(const KeyDef& d, const Bound& b, bool lower, const SimConfig& c, const SetMap* set) {
  const KeyDef* other = find_key(b.other);
  if (satisfies(b, lower, number_of(d, c), number_of(*other, c))) return;
  const SetAt* mine = setting_of(d, set);
  const SetAt* theirs = setting_of(*other, set);
  const SetAt* blamed = (theirs && (!mine || theirs->order > mine->order)) ? theirs : mine;
  // Where the other key's value came from, unless the message is already placed there.
  std::string mine_note, their_note;
  if (set) {
    mine_note = mine ? "" : " (default)";
    their_note = theirs ? (theirs == blamed ? "" : " (" + theirs->where + ")") : " (default)";
  }
  fail(blamed ? blamed->where : "", full_name(d) + " = " + shown(d, c, set) + mine_note + " is out of range: " +
                                        must_be(d) + "; " + b.other + " = " + shown(*other, c, set) + their_note);
}

// The run must end: after run.cycles of a driven plate, at run.t_end, or after run.max_steps.
// The plate is driven when gravity, frequency and amplitude are all on (boundary/plate.hpp's
// Plate::driven(), written out here so that config/ needs nothing above it). The message is
// placed at the last setting of the keys involved (the defaults alone always have an end).
void check_has_an_end(const SimConfig& c, const SetMap* set) {
  const bool driven = c.drive.g > 0 && c.drive.fstar > 0 && c.drive.Gamma > 0;
  const bool has_end_time = c.run.t_end > 0;
  std::string where;
  int latest = 0;
  for (const char* name : {"run.cycles", "run.t_end", "run.max_steps", "drive.g", "drive.fstar", "drive.Gamma"}) {
    const SetAt* s = setting_of(*find_key(name), set);
    if (s && s->order > latest) {
      latest = s->order;
      where = s->where;
    }
  }
  if (!has_end_time && !(driven && c.run.cycles > 0) && c.run.max_steps <= 0)
    fail(where,
         "nothing to run: set run.cycles > 0 (with drive.Gamma > 0 and drive.g > 0), run.t_end > 0 or "
         "run.max_steps > 0");
  if (!has_end_time && !driven && c.run.max_steps > 0)
    fail(where, "run.max_steps alone needs an end time: set run.t_end > 0 (the plate is not driven)");
}

}  // namespace

void check_range(const KeyDef& d, double x, const std::string& head, const std::string& where) {
  if (!std::isfinite(x)) fail(where, head + " is out of range: " + must_be(d, true));
  if (!in_numeric_range(d, x)) fail(where, head + " is out of range: " + must_be(d));
}

void check_config(const SimConfig& c, const SetMap* set) {
  for (const KeyDef& d : key_table()) {
    const SetAt* s = setting_of(d, set);
    check_own(d, c, full_name(d) + " = " + shown(d, c, set), s ? s->where : "");
  }
  for (const KeyDef& d : key_table()) {
    if (d.lo.other) check_against_other(d, d.lo, true, c, set);
    if (d.hi.other) check_against_other(d, d.hi, false, c, set);
  }
  check_has_an_end(c, set);
  check_problem(c, [set](const char* key) {
    const KeyDef* d = find_key(key);
    const SetAt* s = d ? setting_of(*d, set) : nullptr;
    return s ? s->where : std::string();
  });
  // [sweep]'s list (only `granhydro sweep` runs it, but a broken file is refused by every command),
  // placed at the key its message starts with.
  try {
    sweep_points(c.sweep);
  } catch (const ConfigError& e) {
    const std::string msg = e.what();
    const KeyDef* d = find_key(msg.substr(0, msg.find(' ')));
    const SetAt* s = d ? setting_of(*d, set) : nullptr;
    fail(s ? s->where : "", msg);
  }
}

}  // namespace granhydro::config

namespace granhydro {

void validate(const SimConfig& c) { config::check_config(c, nullptr); }

}  // namespace granhydro
