# Locatives (issue #6): the region between A and B is out of bounds, and so is everything within 30
# of the pond, although the goals on both sides of the gap tempt the robot through it. The map is
# decomposed (as LTLMoP's `decompose: True`): the between area, the ring around the pond and the
# free space `others` become pieces of their own, which the controller moves over.
# Run: mnemo simulate locatives.spec --scenario scenario.json --out out/locatives


======== SETTINGS ========

Actions: # List of action propositions and their state (enabled = 1, disabled = 0)
beep, 1

CompileOptions:
parser: structured
use_region_bit_encoding: True
decompose: True

Customs: # List of custom propositions

RegionFile: # Relative path of region description file
locatives.regions

Sensors: # List of sensor propositions and their state (enabled = 1, disabled = 0)
visitor, 1


======== SPECIFICATION ========

Spec: # Specification in structured English
Robot starts in north.

# Out of bounds.
Always not between A and B.
Always not within 30 of pond.

# Patrol both sides of the gap.
Visit north.
Visit south.

# Greet visitors.
If you are sensing visitor then do beep.
If you are not sensing visitor then do not beep.
