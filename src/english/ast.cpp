#include "english/ast.hpp"

namespace mnemo::english {

const char* memory_type(Form f) {
  switch (f) {
    case Form::Once: return "1";
    case Form::While: return "3";
    case Form::Until: return "4";
    case Form::OnlyOnce: return "*1";
    case Form::EventuallyOnlyOnce: return "*2";
    case Form::IfThenOnlyOnce: return "*3";
    case Form::EachTime: return "*4";
    case Form::FirstTime: return "*5";
    default: return "";
  }
}

bool is_mission(Form f) { return f >= Form::SequencedVisit && f <= Form::BoundDelay; }

const char* form_name(Form f) {
  switch (f) {
    case Form::Group: return "group definition";
    case Form::EnvStarts: return "environment initial condition";
    case Form::RobotStarts: return "robot initial condition";
    case Form::SetReset: return "set/reset macro";
    case Form::Toggle: return "toggle macro";
    case Form::Plain: return "requirement";
    case Form::IfThen: return "conditional (if ... then)";
    case Form::Unless: return "conditional (unless)";
    case Form::Iff: return "conditional (if and only if)";
    case Form::Once: return "type 1 (once/after ... from now on/repeatedly)";
    case Form::OnlyOnce: return "type *1 (only once/only after ...)";
    case Form::EventuallyOnlyOnce: return "type *2 (eventually ... only once)";
    case Form::While: return "type 3 (while ...)";
    case Form::IfThenOnlyOnce: return "type *3 (if ... then ... only once)";
    case Form::Until: return "type 4 (... until ...)";
    case Form::EachTime: return "type *4 (after each time ...)";
    case Form::FirstTime: return "type *5 (after the first time ...)";
    case Form::SequencedVisit: return "mission pattern: sequenced visit";
    case Form::OrderedVisit: return "mission pattern: ordered visit";
    case Form::StrictOrderedVisit: return "mission pattern: strict ordered visit";
    case Form::FairVisit: return "mission pattern: fair visit";
    case Form::Patrolling: return "mission pattern: patrolling";
    case Form::SequencedPatrolling: return "mission pattern: sequenced patrolling";
    case Form::OrderedPatrolling: return "mission pattern: ordered patrolling";
    case Form::StrictOrderedPatrolling: return "mission pattern: strict ordered patrolling";
    case Form::FairPatrolling: return "mission pattern: fair patrolling";
    case Form::AtMostVisits: return "mission pattern: restricted avoidance (at most N times)";
    case Form::AtLeastVisits: return "mission pattern: at least N visits";
    case Form::ExactlyVisits: return "mission pattern: exactly N visits";
    case Form::PastAvoidance: return "mission pattern: past avoidance";
    case Form::Wait: return "mission pattern: wait";
    case Form::DelayedReaction: return "mission pattern: delayed reaction";
    case Form::PromptReaction: return "mission pattern: prompt reaction";
    case Form::BoundReaction: return "mission pattern: bound reaction";
    case Form::BoundDelay: return "mission pattern: bound delay";
  }
  return "";
}

}  // namespace mnemo::english
