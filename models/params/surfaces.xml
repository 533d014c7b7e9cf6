<?xml version="1.0"?>
<!-- Ground surfaces for the tyre model (src/tyre/README.md section 3).
     mu: peak traction coefficient, Caterpillar Performance Handbook, traction factors (rubber tyres).
     rolling_resistance: Caterpillar Performance Handbook, rolling resistance factors
       (concrete 2 %, firm maintained dirt 3 %, rutted 25 mm penetration 4 %, 100 mm 8 %,
        loose sand or gravel 10 %, soft mud 20 %).
     slip_peak: practical slip at the traction peak: soils ~0.15 (Wong, Theory of Ground Vehicles
       ch.2: peak thrust of tyres on soil at 15-25 % slip), firm ground ~0.08 (TMeasy road tyres
       sM 0.08-0.12), sand later [est].
     slide_ratio: mu_slide / mu_peak at full slide, after Wong Table 1.3 (average peak and sliding
       adhesion: dry concrete 0.8-0.9 / 0.75, gravel 0.6 / 0.55, dry earth 0.68 / 0.65,
       wet earth 0.55 / 0.4-0.5, packed snow 0.2 / 0.15, ice 0.1 / 0.07). -->
<params>
  <param name="surface.concrete.mu" value="0.90" min="0.01" max="2" source="Cat Performance Handbook traction factor, concrete"/>
  <param name="surface.concrete.rolling_resistance" value="0.02" min="0" max="0.5" source="Cat Performance Handbook: very hard smooth roadway, concrete 2 %"/>
  <param name="surface.concrete.slip_peak" value="0.08" min="0.01" max="0.9" source="[est] firm ground, TMeasy road tyre sM 0.08-0.12"/>
  <param name="surface.concrete.slide_ratio" value="0.88" min="0.05" max="1" source="Wong Table 1.3 dry concrete 0.75 / 0.85"/>

  <param name="surface.dry_clay_loam.mu" value="0.55" min="0.01" max="2" source="Cat Performance Handbook traction factor, clay loam dry"/>
  <param name="surface.dry_clay_loam.rolling_resistance" value="0.03" min="0" max="0.5" source="Cat Performance Handbook: firm dirt roadway flexing slightly 3 %"/>
  <param name="surface.dry_clay_loam.slip_peak" value="0.15" min="0.01" max="0.9" source="[est] soils 15-25 % (Wong ch.2)"/>
  <param name="surface.dry_clay_loam.slide_ratio" value="0.95" min="0.05" max="1" source="Wong Table 1.3 dry earth road 0.65 / 0.68"/>

  <param name="surface.wet_clay_loam.mu" value="0.45" min="0.01" max="2" source="Cat Performance Handbook traction factor, clay loam wet"/>
  <param name="surface.wet_clay_loam.rolling_resistance" value="0.04" min="0" max="0.5" source="Cat Performance Handbook: dirt roadway rutted, 25 mm penetration 4 %"/>
  <param name="surface.wet_clay_loam.slip_peak" value="0.15" min="0.01" max="0.9" source="[est] soils 15-25 % (Wong ch.2)"/>
  <param name="surface.wet_clay_loam.slide_ratio" value="0.82" min="0.05" max="1" source="Wong Table 1.3 wet earth road 0.45 / 0.55"/>

  <param name="surface.rutted_clay.mu" value="0.40" min="0.01" max="2" source="Cat Performance Handbook traction factor, rutted clay loam"/>
  <param name="surface.rutted_clay.rolling_resistance" value="0.08" min="0" max="0.5" source="Cat Performance Handbook: rutted dirt roadway, 100 mm penetration 8 %"/>
  <param name="surface.rutted_clay.slip_peak" value="0.18" min="0.01" max="0.9" source="[est] soft soil peaks later (Wong ch.2, 15-25 %)"/>
  <param name="surface.rutted_clay.slide_ratio" value="0.85" min="0.05" max="1" source="[est] between Wong Table 1.3 wet and dry earth"/>

  <param name="surface.quarry.mu" value="0.65" min="0.01" max="2" source="Cat Performance Handbook traction factor, quarry pit"/>
  <param name="surface.quarry.rolling_resistance" value="0.03" min="0" max="0.5" source="[est] Cat Performance Handbook firm maintained roadway 3 %"/>
  <param name="surface.quarry.slip_peak" value="0.10" min="0.01" max="0.9" source="[est] firm broken rock, between firm ground and soil"/>
  <param name="surface.quarry.slide_ratio" value="0.92" min="0.05" max="1" source="Wong Table 1.3 gravel 0.55 / 0.6"/>

  <param name="surface.loose_gravel.mu" value="0.36" min="0.01" max="2" source="Cat Performance Handbook traction factor, gravel road (loose, not hard)"/>
  <param name="surface.loose_gravel.rolling_resistance" value="0.10" min="0" max="0.5" source="Cat Performance Handbook: loose sand or gravel 10 %"/>
  <param name="surface.loose_gravel.slip_peak" value="0.15" min="0.01" max="0.9" source="[est] loose granular ground, as soils"/>
  <param name="surface.loose_gravel.slide_ratio" value="0.92" min="0.05" max="1" source="Wong Table 1.3 gravel 0.55 / 0.6"/>

  <param name="surface.dry_sand.mu" value="0.20" min="0.01" max="2" source="Cat Performance Handbook traction factor, sand dry"/>
  <param name="surface.dry_sand.rolling_resistance" value="0.10" min="0" max="0.5" source="Cat Performance Handbook: loose sand or gravel 10 %"/>
  <param name="surface.dry_sand.slip_peak" value="0.20" min="0.01" max="0.9" source="[est] frictional sand: thrust still rising at 20 % slip (Wong ch.2)"/>
  <param name="surface.dry_sand.slide_ratio" value="0.90" min="0.05" max="1" source="[est] soils 0.9 (weak peak on frictional soil)"/>

  <param name="surface.wet_sand.mu" value="0.40" min="0.01" max="2" source="Cat Performance Handbook traction factor, sand wet"/>
  <param name="surface.wet_sand.rolling_resistance" value="0.10" min="0" max="0.5" source="Cat Performance Handbook: loose sand or gravel 10 %"/>
  <param name="surface.wet_sand.slip_peak" value="0.15" min="0.01" max="0.9" source="[est] soils 15-25 % (Wong ch.2)"/>
  <param name="surface.wet_sand.slide_ratio" value="0.90" min="0.05" max="1" source="[est] soils 0.9"/>

  <param name="surface.packed_snow.mu" value="0.20" min="0.01" max="2" source="Cat Performance Handbook traction factor, snow packed"/>
  <param name="surface.packed_snow.rolling_resistance" value="0.025" min="0" max="0.5" source="Cat Performance Handbook: snow packed 2.5 %"/>
  <param name="surface.packed_snow.slip_peak" value="0.10" min="0.01" max="0.9" source="[est] firm low-friction ground"/>
  <param name="surface.packed_snow.slide_ratio" value="0.75" min="0.05" max="1" source="Wong Table 1.3 hard-packed snow 0.15 / 0.2"/>

  <param name="surface.ice.mu" value="0.12" min="0.01" max="2" source="Cat Performance Handbook traction factor, ice"/>
  <param name="surface.ice.rolling_resistance" value="0.02" min="0" max="0.5" source="[est] hard smooth surface, as concrete 2 %"/>
  <param name="surface.ice.slip_peak" value="0.06" min="0.01" max="0.9" source="[est] ice peaks at small slip (TMeasy/Pacejka low-mu data 0.05-0.1)"/>
  <param name="surface.ice.slide_ratio" value="0.70" min="0.05" max="1" source="Wong Table 1.3 ice 0.07 / 0.1"/>
</params>
