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
  }
  return "";
}

}  // namespace mnemo::english
