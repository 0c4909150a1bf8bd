#pragma once
/**
 * @file
 * One name table per enum: the names a file or flag spells, giving ToString, Parse and
 * the "expected one of" text from the same list (so they cannot disagree).
 */

#include <initializer_list>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace uavnav::core {

/**
 * The spelled names of an enum's values, in the order they are listed to a user:
 * `static const core::EnumNames<Profile> kNames{{Profile::kPaper, "paper"}, ...};`
 */
template <typename Enum>
class EnumNames {
 public:
  /** The table, in the listed order: each value with the name a user spells. */
  EnumNames(std::initializer_list<std::pair<Enum, const char*>> entries) {
    for (const auto& [value, name] : entries) entries_.emplace_back(value, name);
  }

  /** The value's name ("unknown" for a value not in the table, e.g. a cast integer). */
  std::string ToString(Enum value) const {
    for (const auto& [v, name] : entries_) {
      if (v == value) return name;
    }
    return "unknown";
  }

  /** Whether `name` is one of the names (exact, case-sensitive). */
  bool Contains(const std::string& name) const { return Find(name) != nullptr; }

  /**
   * The value named `name`.
   * @throws std::invalid_argument "<what> must be <Choices()>, got '<name>'" (`what` omitted
   *   when empty) for any other text.
   */
  Enum Parse(const std::string& name, const std::string& what = "") const {
    if (const Enum* value = Find(name)) return *value;
    throw std::invalid_argument((what.empty() ? "" : what + " ") + "must be " + Choices() +
                                ", got '" + name + "'");
  }

  /** "a or b" for two names, "one of a, b, c" for more: the end of "must be ...". */
  std::string Choices() const {
    if (entries_.size() == 2) return entries_[0].second + " or " + entries_[1].second;
    std::string text = "one of ";
    for (size_t i = 0; i < entries_.size(); ++i) text += (i ? ", " : "") + entries_[i].second;
    return text;
  }

  /** "a, b or c": the list inside "(expected ...)". */
  std::string List() const {
    std::string text;
    for (size_t i = 0; i < entries_.size(); ++i) {
      if (i > 0) text += i + 1 == entries_.size() ? " or " : ", ";
      text += entries_[i].second;
    }
    return text;
  }

  /** The names joined by `separator`: "a, b, c". */
  std::string Joined(const std::string& separator = ", ") const {
    std::string text;
    for (size_t i = 0; i < entries_.size(); ++i) text += (i ? separator : "") + entries_[i].second;
    return text;
  }

  /** The names in table order. */
  std::vector<std::string> Names() const {
    std::vector<std::string> names;
    for (const auto& entry : entries_) names.push_back(entry.second);
    return names;
  }

 private:
  const Enum* Find(const std::string& name) const {
    for (const auto& entry : entries_) {
      if (entry.second == name) return &entry.first;
    }
    return nullptr;
  }

  std::vector<std::pair<Enum, std::string>> entries_;
};

}  // namespace uavnav::core
