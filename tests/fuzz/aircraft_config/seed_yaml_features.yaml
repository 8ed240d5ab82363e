# Hand-made: YAML features a person may use (anchors, aliases, flow style, tags, a second document).
schema_version: 1
name: &n "fuzz \u00e9 craft"
environment: {density_kg_m3: 1.225, gravity_m_s2: !!float 9.81, speed_of_sound_m_s: 340.3}
mass: &m
  mass_kg: 2200.0
  inertia_kg_m2: [[1433, 0, 660], [0, 4973, 0], [660, 0, 4099]]
copy: *m
main_rotor: ? radius_m
  : 4.91
---
second: document
...
