// The sentences of both grammars as trees, before any meaning is given to them (layer 1 of 3).
//
// Conditions and requirements share one expression tree: a proposition name, true/false, the
// connectives, the group quantifiers `any G` / `all G`, `start of` / `end of`, and the tense phrases
// ("you are sensing s", "you were in r", "you have visited r") as a Tensed node over their body, and
// the locative phrases (`near r`, `within 40 of r`, `between a and b`, decompose/locative.hpp) as
// region propositions of their own. Every node keeps its columns, so the meaning layer can point at
// the words it rejects.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "decompose/locative.hpp"
#include "english/lexer.hpp"

namespace mnemo::english {

// Which of the two grammars a file is written in.
// LTLMoP's (`parser: structured`), the paper's (`parser: memory`), and LTLMoP's raw LTL (`parser: ltl`,
// english/ltl_spec.hpp: no sentences, so no tree).
enum class Grammar { Structured, Memory, Ltl };

enum class Tense { Present, Past, Perfect };
// What a tense phrase's verb says its body is: `sensing` anything, `activating`/`in`/`visited` robot
// propositions only.
enum class Verb { Sense, Activate, In };

struct Expr;
using ExprPtr = std::shared_ptr<const Expr>;

struct Expr {
  enum Kind { Name, Locative, True, False, Not, And, Or, Any, All, StartOf, EndOf, Tensed } kind = Name;
  std::string name;          // Name, Any, All: the proposition or group; Locative: locative.name()
  decompose::Locative locative;  // Locative: the phrase, located
  Tense tense = Tense::Present;  // Tensed
  Verb verb = Verb::Sense;       // Tensed
  ExprPtr a, b;              // operands (Not, StartOf, EndOf, Tensed use a)
  int column = 1, length = 1;
};

// A requirement: what the robot (or the environment) must do.
struct Requirement {
  enum Kind {
    Safety,      // do / always / never / don't / activate / sense: G(X phi)
    Visit,       // visit / go to: GF in grammar 1, at least once (type 2) in grammar 2
    Repeatedly,  // repeatedly / infinitely often: GF
    Stay,        // stay there
    VisitAndStay // go to r and stay there
  } kind = Safety;
  ExprPtr expr;              // absent for Stay; an All node for "visit all G"
  bool at_least_once = false;  // "at least once" was written
  bool eventually = false;     // "eventually" was written
  int column = 1, length = 1;
};

// Each sentence form of both grammars; Table I's types are named as in the paper.
enum class Form {
  Group,          // group G is a, b, c
  EnvStarts,      // env starts with ...
  RobotStarts,    // robot starts [in r] [with ...]
  SetReset,       // p is set on C and reset on R
  Toggle,         // p is toggled on C
  Plain,          // R (grammar 2: a visit alone is type 2)
  IfThen,         // if C then R
  Unless,         // R unless C
  Iff,            // R if and only if C
  Once,           // type 1: once C then R from now on / after C then R repeatedly
  OnlyOnce,       // type *1: only once / only after C then R ...
  EventuallyOnlyOnce,  // type *2: eventually R only once
  While,          // type 3: while C then R
  IfThenOnlyOnce, // type *3: if C then [eventually] R only once
  Until,          // type 4: after/once C1 then R until C2
  EachTime,       // type *4: after each time C, R
  FirstTime,      // type *5: after the first time C, R
  // Mission patterns of Menghi et al., "Specification Patterns for Robotic Missions" (TSE 2019),
  // mission_parser.cpp / mission_patterns.cpp. Future avoidance is type 1 ("once you have visited
  // A, never go to B"), instantaneous reaction is IfThen ("whenever C, R").
  SequencedVisit,          // visit A, then B, then C
  OrderedVisit,            // visit A, B and C in this order
  StrictOrderedVisit,      // visit A, B and C in strict order
  FairVisit,               // visit A, B and C fairly
  Patrolling,              // patrol A, B and C
  SequencedPatrolling,     // patrol A, B and C in sequence
  OrderedPatrolling,       // patrol A, B and C in this order
  StrictOrderedPatrolling, // patrol A, B and C in strict order
  FairPatrolling,          // patrol A, B and C fairly
  AtMostVisits,            // visit A at most N times (restricted avoidance)
  AtLeastVisits,           // visit A at least N times
  ExactlyVisits,           // visit A exactly N times
  PastAvoidance,           // never R before C
  Wait,                    // stay in A until C
  DelayedReaction,         // after each time C, R eventually
  PromptReaction,          // after each time C, R next
  BoundReaction,           // after each time C, R within N steps
  BoundDelay,              // after each time C, R next, and only then
};

struct NameRef {
  std::string name;
  int column = 1, length = 1;
};

struct Sentence {
  Form form = Form::Plain;
  int index = 0;            // position among the file's sentences
  SentenceSource source;
  ExprPtr cond, cond2;      // condition; Until's reset condition; set/reset's events
  Requirement req;
  NameRef name;             // Group's / SetReset's / Toggle's proposition
  std::vector<NameRef> members;  // Group (a locative member under Locative::name())
  std::vector<ExprPtr> member_exprs;  // Group: per member, its Locative node, or null for a name
  ExprPtr init_region;      // RobotStarts: in ...
  ExprPtr init_with;        // EnvStarts / RobotStarts: with ... (True/False nodes mean "all")
  std::vector<ExprPtr> places;  // mission patterns: the places, in the sentence's order
  int count = 0;                // AtMost/AtLeast/ExactlyVisits: N; BoundReaction: the steps
};

// A mission pattern's form (SequencedVisit ... BoundDelay): compiled by mission_patterns.cpp.
bool is_mission(Form f);

// The Table I type of a form, as the paper writes it ("1", "*4"), or "" for the base grammar.
const char* memory_type(Form f);
const char* form_name(Form f);

}  // namespace mnemo::english
