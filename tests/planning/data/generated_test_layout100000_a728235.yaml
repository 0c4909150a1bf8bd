# A fixed scenario written by uavnav (numbers with 17 significant digits, so that it
# loads back to exactly the same obstacles).
name: "generated_test[100000]"
bounds: {min: [0, 0, 0], max: [60, 60, 30]}
min_altitude: 0.5
start: [10, 10, 5]
goal: [50, 50, 10]
static_obstacles:
  - {name: s0_sphere, shape: sphere, radius: 3.2025776823480747, position: [23.557415616336559, 25.301656926428532, 5.8786391371532778]}
  - {name: s1_box, shape: box, size: [6.2851180028372502, 2.4877198749691773, 13.636553901117436], rpy: [0, 0, 17.872614453873979], position: [29.955352975320423, 30.345043362332845, 6.6923390650608381]}
  - {name: s2_box, shape: box, size: [11.649141664848162, 3.329297950730647, 10.268821175262094], rpy: [0, 0, 7.0649150944053059], position: [32.412776795335226, 31.750040183610022, 6.4455299785706632]}
  - {name: s3_cylinder, shape: cylinder, radius: 2.7537380183355151, height: 29.791760580310402, position: [25.496710012952487, 19.281073046903938, 11.465487267648736]}
  - {name: s4_cylinder, shape: cylinder, radius: 2.7769538699556535, height: 24.071029461382949, position: [36.156627221324356, 26.604407039095346, 12.477536192834892]}
dynamic_obstacles:
  - {name: d0_circular, shape: box, size: [1.9963112441401194, 1.8722489412913874, 1.866793500473831],
     trajectory: {type: circular, center: [39.277110248884959, 44.798919109686544, 10.122651801622144], radius: 3.3386006601641078, angular_speed: -0.12813453475618519, plane: xy}}
  - {name: d1_lissajous, shape: sphere, radius: 1.242502358799656,
     trajectory: {type: lissajous, center: [27.480087711994862, 23.894615762792881, 7.0520956616973072], amplitude: [1.7757089526984964, 3.3753794508105321, 1.0908082683474187], angular_speed: 0.09380493819791097, multipliers: [1, 1, 2], axis_phase: [283.96832758735468, 127.55714463880182, 248.63309776956146]}}
  - {name: d2_line_wave, shape: cylinder, radius: 1.1941685016429777, height: 1.5052128521207897,
     trajectory: {type: line_wave, start: [18.191786570798634, 14.019262199991468, 5.2023069905020769], end: [18.552134818948446, 23.314724011968334, 5.2023069905020769], angular_speed: -0.23985334512511089, wave_amplitude: 1.0642439079385411, wave_cycles: 3}}
  - {name: d3_helix, shape: sphere, radius: 1.5437058072819541,
     trajectory: {type: helix, center: [29.924024331613527, 23.235892689111626, 8.2672838601445839], radius: 2.6398051458330452, angular_speed: 0.23958562699283484, vertical_amplitude: 1.3307663291819867, vertical_cycles: 2}}
  - {name: d4_vertical, shape: cylinder, radius: 1.0217956698938653, height: 1.6424370152769059,
     trajectory: {type: vertical, center: [23.092479372362902, 22.786328413710677, 7.5909911795231295], amplitude: 2.5648561545926167, angular_speed: -0.4685781970645273}}
  - {name: d5_asymmetric, shape: sphere, radius: 1.4583128165649517,
     trajectory: {type: asymmetric, center: [20.992999767365195, 19.018734513140412, 6.4137991096710554], semi_axes: [2.9746995619858945, 3.4255952039106061], angular_speed: -0.21246636390990192, asymmetry: 0.57750016483431399, plane: xy}}
  - {name: d6_vertical, shape: cylinder, radius: 1.0015668103239219, height: 1.8362252189539041,
     trajectory: {type: vertical, center: [37.512160504245678, 38.962485736846709, 7.489285493547035], amplitude: 2.9152984452711714, angular_speed: 0.45685291463061956}}
episode:
  random_phase: true
