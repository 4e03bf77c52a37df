# LTLMoP's raw LTL in the Spec section (docs/grammar.md, "parser: ltl").
# Run: mnemo compile ltl.spec --explain


======== SETTINGS ========

Actions: # List of action propositions and their state (enabled = 1, disabled = 0)
light, 1
beep, 1

CompileOptions:
parser: ltl
use_region_bit_encoding: True
decompose: True

Customs: # List of custom propositions
busy

RegionFile: # Relative path of region description file
rooms.regions

Sensors: # List of sensor propositions and their state (enabled = 1, disabled = 0)
bell, 1
smoke, 1


======== SPECIFICATION ========

Spec: # Specification in LTL: the environment's formulas, a line of dashes, the robot's
# The environment: no bell at the start, and the smoke clears infinitely often.
!e.bell & !e.smoke
[]<>(!e.smoke)
----------------
s.hall & !s.light & !s.beep & !s.busy
[]<>(s.kitchen)
[]<>(s.office | e.smoke)              # patrol the office unless there is smoke
[](next(e.smoke) <-> next(s.beep))    # beep exactly while sensing smoke
[](next(s.busy) <-> ((e.bell | s.busy) & !next(s.office)))
[](s.garden -> !next(s.light))
