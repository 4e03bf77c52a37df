# The restaurant of Raman, Xu and Kress-Gazit (IROS 2012), written in LTLMoP's raw LTL
# (`parser: ltl`): the environment's assumptions, a line of dashes, then the robot's guarantees,
# one formula a line. `s.kitchen` means the robot is in the kitchen; the map's topology is added
# by the compiler. Compile with `mnemo compile restaurant_ltl.spec --explain`.
#
# It forgets the truck, as the paper says raw LTL does (its Problem 2). Written in LTL, the task gets
# no memory proposition and no stay-there condition: `wear_tux` follows `truck` only while the truck
# is sensed, and the executor sets a state's actions only when the robot arrives in its region. In
# the paper's story (story.json) the truck is at the dock from 1.0 s to 1.5 s, while the robot drives
# from the entrance to the check-in desk; when it arrives the truck has gone, the move with
# `wear_tux` is dropped, and the robot never wears the tuxedo (0 rows of trace.jsonl have it):
#   mnemo simulate restaurant_ltl.spec --scenario story.json --out ltl
# restaurant.spec says it in English ("After the first time you have sensed truck, go to
# loading_dock."): mnemo makes the memory proposition m_truck, set at 1.0 s in the entrance, and the
# robot goes to the dock and wears the tuxedo from 27.6 s on. docs/tutorial.md draws both runs.


======== SETTINGS ========

Actions: # List of action propositions and their state (enabled = 1, disabled = 0)
wear_tux, 1

CompileOptions:
parser: ltl
decompose: False

Customs: # List of custom propositions
served

RegionFile: # Relative path of region description file
restaurant.regions

Sensors: # List of sensor propositions and their state (enabled = 1, disabled = 0)
truck, 1
customer, 1
order, 1


======== SPECIFICATION ========

Spec: # Specification in LTL (LTLMoP's parser: ltl)
# The environment: no order is ever pending forever.
!e.order
[]<>(!e.order)
--------
s.entrance & !s.wear_tux & !s.served
[]<>(s.check_in_desk)
# Wear the tuxedo exactly when a truck is at the dock.
[](next(s.wear_tux) <-> next(e.truck))
# served remembers a customer's order until the robot reaches the kitchen.
[](next(s.served) <-> ((e.order | s.served) & !next(s.kitchen)))
[]<>(!s.served)
[](next(s.served) -> !next(s.room1))   # never wander into room1 with an order pending
