# A task of issue #22: the pharmacy is forbidden, yet the robot must visit it.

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
Always not pharmacy.
Visit pharmacy.
