# The memory forms of Table I of Raman, Xu and Kress-Gazit (IROS 2012) (docs/grammar.md).
# Run: mnemo compile memory.spec --explain


======== SETTINGS ========

Actions: # List of action propositions and their state (enabled = 1, disabled = 0)
light, 1
beep, 1

CompileOptions:
parser: memory
use_region_bit_encoding: True
decompose: False

Customs: # List of custom propositions
busy

RegionFile: # Relative path of region description file
rooms.regions

Sensors: # List of sensor propositions and their state (enabled = 1, disabled = 0)
bell, 1
smoke, 1


======== SPECIFICATION ========

Spec: # Specification in structured English
Robot starts in hall

Visit kitchen
Eventually visit office only once
Once you have sensed smoke then do beep from now on
Only once you have visited garden then do light
While you are sensing bell then visit hall at least once
If you are sensing bell then visit office only once
After you have sensed smoke then visit garden until you are sensing bell
After each time you have sensed bell, go to office
After the first time you have sensed smoke, go to kitchen
