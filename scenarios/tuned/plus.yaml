# The "plus" controller of ppfc-sim compare: the paper's PPFC (Table I) with
# these keys laid over it (an overlay, app/scenario/overlay.hpp).
# A placeholder with better measured gains until ppfc-sim tune writes its
# result here.
controller: {k_d: 8.0e+07, k_a: 6.0e+05}
