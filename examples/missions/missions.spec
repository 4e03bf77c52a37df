# The mission patterns of Menghi et al. (TSE 2019) as sentences of the memory grammar (docs/grammar.md).
# Run: mnemo compile missions.spec --explain


======== SETTINGS ========

Actions: # List of action propositions and their state (enabled = 1, disabled = 0)
beep, 1
light, 1

CompileOptions:
parser: memory
decompose: False

Customs: # List of custom propositions

RegionFile: # Relative path of region description file
rooms.regions

Sensors: # List of sensor propositions and their state (enabled = 1, disabled = 0)
alarm, 1
call, 1


======== SPECIFICATION ========

Spec: # Specification in structured English
Env starts with false
Robot starts in corridor with false

Visit lab, then pharmacy.
Patrol hall and ward in strict order.
Visit lab at most 2 times.
Never go to pharmacy before you have sensed call.
After each time you have sensed alarm, do beep within 2 steps.
Visit hall and pharmacy fairly.
After each time you have sensed call, do light next, and only then.
Infinitely often call
