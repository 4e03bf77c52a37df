# A task for the tests of `mnemo play` (unrealizable): the user plays the robot against the
# environment's counterstrategy. The robot must stay where it is while the alarm is on, and the
# environment may keep the alarm on for ever, so the lab is never reached.

======== SETTINGS ========

Actions: # List of action propositions and their state (enabled = 1, disabled = 0)
beep, 1

CompileOptions:
parser: memory
use_region_bit_encoding: True
decompose: False

Customs: # List of custom propositions

RegionFile: # Relative path of region description file
wing.regions

Sensors: # List of sensor propositions and their state (enabled = 1, disabled = 0)
alarm, 1


======== SPECIFICATION ========

Spec: # Specification in structured English
Robot starts in lobby.
Always not pharmacy.
If you are sensing alarm then stay there.
Do beep if and only if you are sensing alarm.
Visit lab.
