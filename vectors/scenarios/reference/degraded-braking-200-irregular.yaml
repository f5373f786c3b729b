# Reference case 2 (plant.md): case 1 with lateral irregularities, a 700 m pattern
# repeated. The pattern (patterns/alignment-b176-low-700m.txt, stored in the repo) is one
# exactly periodic 700 m period of the ERRI B176 low-level alignment spectrum, wavelengths
# 3..150 m, generated with seed 176 by odosil.track3d.b176_periodic_pattern (the file's
# header; a test regenerates and compares it).
include: degraded-braking-200.yaml
name: ref-degraded-braking-200-irregular

track:
  irregularities:
    alignment:
      kind: pattern
      file: patterns/alignment-b176-low-700m.txt
      spacing_m: 0.25
