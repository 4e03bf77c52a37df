# The restaurant of Raman, Xu and Kress-Gazit (IROS 2012), written in LTLMoP's raw LTL
# (`parser: ltl`): the environment's assumptions, a line of dashes, then the robot's guarantees,
# one formula a line. `s.kitchen` means the robot is in the kitchen; the map's topology is added
# by the compiler. Compile with `mnemo compile restaurant_ltl.spec --explain`.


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
