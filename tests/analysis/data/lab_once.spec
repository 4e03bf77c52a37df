# A task of issue #22: the lab may be visited only once, yet the robot must visit it again and again.
# It is unsynthesizable even with the environment's help (sys-liveness-unsat).

======== SETTINGS ========

Actions: # List of action propositions and their state (enabled = 1, disabled = 0)

CompileOptions:
parser: memory
use_region_bit_encoding: True
decompose: False

Customs: # List of custom propositions

RegionFile: # Relative path of region description file
wing.regions

Sensors: # List of sensor propositions and their state (enabled = 1, disabled = 0)


======== SPECIFICATION ========

Spec: # Specification in structured English
Robot starts in lobby.
Eventually visit lab only once.
Repeatedly visit lab.
