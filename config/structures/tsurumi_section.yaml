# A section of a cable-stayed deck like the Tsurumi Fairway Bridge's (B = 38 m), per unit span.
# ASSUMED values of the order of such decks (the thesis gives none): 20 t/m, radius of gyration
# 9.5 m, first vertical bending 0.30 Hz and first torsion 0.80 Hz, 0.5% structural damping.
name: tsurumi-like section
mass: 20000.0            # [kg/m]
inertia: 1.805e6         # [kg m^2/m] = m r^2, r = 9.5 m
heave_frequency: 0.30    # [Hz]
pitch_frequency: 0.80    # [Hz]
heave_damping: 0.005
pitch_damping: 0.005
