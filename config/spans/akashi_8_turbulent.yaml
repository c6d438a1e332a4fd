# The default span in turbulent wind: the same 8 Akashi sections, held still (zero forced motion
# amplitude would leave only buffeting; a small rotation keeps self-excited loads in the picture),
# with the gust generator streaming config/wind/open_terrain.yaml to every section.
name: akashi_8_turbulent
description: 8 sections of the Akashi Kaikyo central span in turbulent wind, lock-step
dds:
  domain_id: 0
air_density: 1.225
time_step: 0.01          # [s], equal to the wind's time step: gust samples pair exactly
steps: 3000
gust:
  source: dds
  wind: open_terrain     # config/wind/open_terrain.yaml
  # no timeout_s: a motion waits for its gust (a restarted generator fills in); with timeout_s a
  # section uses zero gust after that long, flagged 512 (for real-time rigs)
model:
  memory: exact
  interpolation: quadratic
  initial_history: steady   # the wind has blown since ever: no start-up spike from the first gust
motion:
  kind: harmonic
  dof: alpha
  amplitude: 0.005
  frequency_hz: 0.15
  ramp_periods: 1
  pacing: lock_step
  timeout_s: 10
sections:
  - {id: 1, y: -871.1, deck: akashi, influence_length: 248.9, mean_wind_speed: 40.0}
  - {id: 2, y: -622.2, deck: akashi, influence_length: 248.9, mean_wind_speed: 40.0}
  - {id: 3, y: -373.3, deck: akashi, influence_length: 248.9, mean_wind_speed: 40.0}
  - {id: 4, y: -124.4, deck: akashi, influence_length: 248.9, mean_wind_speed: 40.0}
  - {id: 5, y:  124.4, deck: akashi, influence_length: 248.9, mean_wind_speed: 40.0}
  - {id: 6, y:  373.3, deck: akashi, influence_length: 248.9, mean_wind_speed: 40.0}
  - {id: 7, y:  622.2, deck: akashi, influence_length: 248.9, mean_wind_speed: 40.0}
  - {id: 8, y:  871.1, deck: akashi, influence_length: 248.9, mean_wind_speed: 40.0}
