// The task's propositions as the English speaks of them (sensors, actions, customs, memory
// propositions, regions), and its groups. Formulas of the meaning layer use these indices, with
// each region a proposition of its own as in the paper (pi_r), and one extra atom standing for
// "stay there" (X bits <-> bits); the pipeline later encodes regions and the stay on the bits.
#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "diag/diagnostic.hpp"

namespace mnemo::english {

enum class PropKind { Sensor, Action, Custom, Memory, Region, Stay };

struct TaskProposition {
  std::string name;
  PropKind kind = PropKind::Custom;
};

struct Group {
  std::string name;
  std::vector<std::string> members;  // proposition names (a locative under Locative::name())
  int sentence = -1;  // defined by this sentence
  int line = 0;
  std::vector<std::string> words;    // per member, as written ("between tree and wall")
};

class Vocabulary {
 public:
  int add(const std::string& name, PropKind kind);
  // A memory proposition named after `stem`, made unique among every name already taken.
  int add_memory(const std::string& stem);

  const std::vector<TaskProposition>& propositions() const { return props_; }
  const TaskProposition& operator[](int var) const { return props_[static_cast<std::size_t>(var)]; }
  std::vector<std::string> names() const;
  int find(const std::string& name) const;  // -1 when unknown
  int stay() const { return stay_; }
  bool is_robot(int var) const { return props_[static_cast<std::size_t>(var)].kind != PropKind::Sensor; }

  // Sensors and actions declared with 0 in the .spec: known, but not part of the task.
  std::vector<std::string> disabled;

  std::map<std::string, Group> groups;                 // defined so far
  std::map<std::string, Group> all_groups;             // every group the file defines (for "used before")

 private:
  std::vector<TaskProposition> props_;
  std::map<std::string, int> index_;
  int stay_ = -1;
};

}  // namespace mnemo::english
