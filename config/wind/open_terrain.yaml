# Turbulence for a long-span bridge deck over open water or open terrain (MODEL.md typical values).
# Units SI.  Intensity = sigma / U of each section; length scales are integral scales xL.
name: open terrain, long span
description: von Karman spectra, I_u = 0.10, I_w = 0.05, xL_u = 100 m, xL_w = xL_u / 12, Davenport coherence
spectrum: von_karman     # von_karman | kaimal
time_step: 0.01          # [s] of the gust samples (the motion's time step pairs them exactly)
seed: 2024
duration: 600            # [s] for --csv; a DDS run follows the motion source
lead_time: 2.0           # [s] the gust node publishes this far ahead of the motion source
u: {intensity: 0.10, length_scale: 100.0, coherence_decay: 10.0}
w: {intensity: 0.05, length_scale: 8.33, coherence_decay: 6.5}
