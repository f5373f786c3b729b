# Found by `odosil falsify vectors/spaces/default.yaml --out DIR --budget 60 --workers 2
# --seed 15` on the firmware of c22be43: run r000001 (the 2nd run), shrunk in 24 runs
# (speed.scmt). A reversal at 69 km/h on low adhesion (hysteretic, mu 0.109) with wheels
# 16 % off the configured diameter (tolerance 0.175): SCMT dead-reckons the reverse run to
# rest, and its dead-reckoned bounds keep their sign until an axle shows rest or the other
# way. The train came to rest and crept forward by less than one edge, without an edge: at
# t = 189.67 s it moved at +5.4e-6 m/s outside SCMT's [-0.94, 0] m/s (and once the first
# forward edge released the clamp, the carried bound restarted from 0, below a true
# 0.008 m/s). Fixed in scmt.c: once the bounds have reached rest, the report allows the rest
# bound sqrt(2 a_max G) the other way (the distance's one-edge allowance covers the creep),
# and the carried bound starts from it when an axle shows the creep.
name: falsify-dead-reckoned-stop-creeps-back
seed: 113972573746149
max_duration_s: 642.0
vehicle:
  preset: hs-bobo
  model: full3d
  overrides:
    wheelsets:
      0: {wheel_diameter_m: 0.750660598}
      1: {wheel_diameter_m: 0.747752292}
      2: {wheel_diameter_m: 0.906012921}
      3: {wheel_diameter_m: 1.021866684}
train:
  trailing_mass_kg: 147000.0
  trailing_brake_decel_mps2: 0.765
  trailing_davis: {a_N: 4000, b_N_per_mps: 60, c_N_per_mps2: 4}
track:
  length_m: 852000.0
  gradient:
  - {from_m: 0.0, permille: -10.8}
  - {from_m: 428474.7, permille: -17.9}
  adhesion:
  - {from_m: 0.0, model: hysteretic, mu: 0.109, mu_k: 0.0769}
  balises:
  - {position_m: 1706.04764, group_id: 1, accuracy_m: 1.17}
  - {position_m: 3510.69614, group_id: 2, accuracy_m: 1.17}
  - {position_m: 5315.34464, group_id: 3, accuracy_m: 1.17}
  - {position_m: 7119.99314, group_id: 4, accuracy_m: 1.17}
  - {position_m: 8924.64164, group_id: 5, accuracy_m: 1.17}
  - {position_m: 10729.2901, group_id: 6, accuracy_m: 1.17}
  - {position_m: 12533.9386, group_id: 7, accuracy_m: 1.17}
  - {position_m: 14338.5871, group_id: 8, accuracy_m: 1.17}
  - {position_m: 16143.2356, group_id: 9, accuracy_m: 1.17}
  - {position_m: 17947.8841, group_id: 10, accuracy_m: 1.17}
  - {position_m: 19752.5326, group_id: 11, accuracy_m: 1.17}
  - {position_m: 21557.1811, group_id: 12, accuracy_m: 1.17}
  - {position_m: 23361.8296, group_id: 13, accuracy_m: 1.17}
  - {position_m: 25166.4781, group_id: 14, accuracy_m: 1.17}
  - {position_m: 26971.1266, group_id: 15, accuracy_m: 1.17}
  - {position_m: 28775.7751, group_id: 16, accuracy_m: 1.17}
  - {position_m: 30580.4236, group_id: 17, accuracy_m: 1.17}
  - {position_m: 32385.0721, group_id: 18, accuracy_m: 1.17}
  - {position_m: 34189.7206, group_id: 19, accuracy_m: 1.17}
  - {position_m: 35994.3691, group_id: 20, accuracy_m: 1.17}
  - {position_m: 37799.0176, group_id: 21, accuracy_m: 1.17}
  - {position_m: 39603.6661, group_id: 22, accuracy_m: 1.17}
  - {position_m: 41408.3146, group_id: 23, accuracy_m: 1.17}
  - {position_m: 43212.9631, group_id: 24, accuracy_m: 1.17}
  - {position_m: 45017.6116, group_id: 25, accuracy_m: 1.17}
  - {position_m: 46822.2601, group_id: 26, accuracy_m: 1.17}
  - {position_m: 48626.9086, group_id: 27, accuracy_m: 1.17}
  - {position_m: 50431.5571, group_id: 28, accuracy_m: 1.17}
  - {position_m: 52236.2056, group_id: 29, accuracy_m: 1.17}
  - {position_m: 54040.8541, group_id: 30, accuracy_m: 1.17}
  - {position_m: 55845.5026, group_id: 31, accuracy_m: 1.17}
  - {position_m: 57650.1511, group_id: 32, accuracy_m: 1.17}
  - {position_m: 59454.7996, group_id: 33, accuracy_m: 1.17}
  - {position_m: 61259.4481, group_id: 34, accuracy_m: 1.17}
  - {position_m: 63064.0966, group_id: 35, accuracy_m: 1.17}
  - {position_m: 64868.7451, group_id: 36, accuracy_m: 1.17}
  - {position_m: 66673.3936, group_id: 37, accuracy_m: 1.17}
  - {position_m: 68478.0421, group_id: 38, accuracy_m: 1.17}
  - {position_m: 70282.6906, group_id: 39, accuracy_m: 1.17}
  - {position_m: 72087.3391, group_id: 40, accuracy_m: 1.17}
  - {position_m: 73891.9876, group_id: 41, accuracy_m: 1.17}
  - {position_m: 75696.6361, group_id: 42, accuracy_m: 1.17}
  - {position_m: 77501.2846, group_id: 43, accuracy_m: 1.17}
  - {position_m: 79305.9331, group_id: 44, accuracy_m: 1.17}
  - {position_m: 81110.5816, group_id: 45, accuracy_m: 1.17}
  - {position_m: 82915.2301, group_id: 46, accuracy_m: 1.17}
  - {position_m: 84719.8786, group_id: 47, accuracy_m: 1.17}
  - {position_m: 86524.5271, group_id: 48, accuracy_m: 1.17}
  - {position_m: 88329.1756, group_id: 49, accuracy_m: 1.17}
  - {position_m: 90133.8241, group_id: 50, accuracy_m: 1.17}
  - {position_m: 91938.4726, group_id: 51, accuracy_m: 1.17}
  - {position_m: 93743.1211, group_id: 52, accuracy_m: 1.17}
  - {position_m: 95547.7696, group_id: 53, accuracy_m: 1.17}
  - {position_m: 97352.4181, group_id: 54, accuracy_m: 1.17}
  - {position_m: 99157.0666, group_id: 55, accuracy_m: 1.17}
  - {position_m: 100961.715, group_id: 56, accuracy_m: 1.17}
  - {position_m: 102766.364, group_id: 57, accuracy_m: 1.17}
  - {position_m: 104571.012, group_id: 58, accuracy_m: 1.17}
  - {position_m: 106375.661, group_id: 59, accuracy_m: 1.17}
  - {position_m: 108180.309, group_id: 60, accuracy_m: 1.17}
  - {position_m: 109984.958, group_id: 61, accuracy_m: 1.17}
  - {position_m: 111789.606, group_id: 62, accuracy_m: 1.17}
  - {position_m: 113594.255, group_id: 63, accuracy_m: 1.17}
  - {position_m: 115398.903, group_id: 64, accuracy_m: 1.17}
  - {position_m: 117203.552, group_id: 65, accuracy_m: 1.17}
  - {position_m: 119008.2, group_id: 66, accuracy_m: 1.17}
  - {position_m: 120812.849, group_id: 67, accuracy_m: 1.17}
  - {position_m: 122617.497, group_id: 68, accuracy_m: 1.17}
  - {position_m: 124422.146, group_id: 69, accuracy_m: 1.17}
  - {position_m: 126226.794, group_id: 70, accuracy_m: 1.17}
  - {position_m: 128031.443, group_id: 71, accuracy_m: 1.17}
  - {position_m: 129836.091, group_id: 72, accuracy_m: 1.17}
  - {position_m: 131640.74, group_id: 73, accuracy_m: 1.17}
  - {position_m: 133445.388, group_id: 74, accuracy_m: 1.17}
  - {position_m: 135250.037, group_id: 75, accuracy_m: 1.17}
  - {position_m: 137054.685, group_id: 76, accuracy_m: 1.17}
  - {position_m: 138859.334, group_id: 77, accuracy_m: 1.17}
  - {position_m: 140663.982, group_id: 78, accuracy_m: 1.17}
  - {position_m: 142468.631, group_id: 79, accuracy_m: 1.17}
  - {position_m: 144273.279, group_id: 80, accuracy_m: 1.17}
  - {position_m: 146077.928, group_id: 81, accuracy_m: 1.17}
  - {position_m: 147882.576, group_id: 82, accuracy_m: 1.17}
  - {position_m: 149687.225, group_id: 83, accuracy_m: 1.17}
  - {position_m: 151491.873, group_id: 84, accuracy_m: 1.17}
  - {position_m: 153296.522, group_id: 85, accuracy_m: 1.17}
  - {position_m: 155101.17, group_id: 86, accuracy_m: 1.17}
  - {position_m: 156905.819, group_id: 87, accuracy_m: 1.17}
  - {position_m: 158710.467, group_id: 88, accuracy_m: 1.17}
  - {position_m: 160515.116, group_id: 89, accuracy_m: 1.17}
  - {position_m: 162319.764, group_id: 90, accuracy_m: 1.17}
  - {position_m: 164124.413, group_id: 91, accuracy_m: 1.17}
  - {position_m: 165929.061, group_id: 92, accuracy_m: 1.17}
  - {position_m: 167733.71, group_id: 93, accuracy_m: 1.17}
  - {position_m: 169538.358, group_id: 94, accuracy_m: 1.17}
  - {position_m: 171343.007, group_id: 95, accuracy_m: 1.17}
  - {position_m: 173147.655, group_id: 96, accuracy_m: 1.17}
  - {position_m: 174952.304, group_id: 97, accuracy_m: 1.17}
  - {position_m: 176756.952, group_id: 98, accuracy_m: 1.17}
  - {position_m: 178561.601, group_id: 99, accuracy_m: 1.17}
  - {position_m: 180366.249, group_id: 100, accuracy_m: 1.17}
  - {position_m: 182170.898, group_id: 101, accuracy_m: 1.17}
  - {position_m: 183975.546, group_id: 102, accuracy_m: 1.17}
  - {position_m: 185780.195, group_id: 103, accuracy_m: 1.17}
  - {position_m: 187584.843, group_id: 104, accuracy_m: 1.17}
  - {position_m: 189389.492, group_id: 105, accuracy_m: 1.17}
  - {position_m: 191194.14, group_id: 106, accuracy_m: 1.17}
  - {position_m: 192998.789, group_id: 107, accuracy_m: 1.17}
  - {position_m: 194803.437, group_id: 108, accuracy_m: 1.17}
  - {position_m: 196608.086, group_id: 109, accuracy_m: 1.17}
  - {position_m: 198412.734, group_id: 110, accuracy_m: 1.17}
  - {position_m: 200217.382, group_id: 111, accuracy_m: 1.17}
  - {position_m: 202022.031, group_id: 112, accuracy_m: 1.17}
  - {position_m: 203826.679, group_id: 113, accuracy_m: 1.17}
  - {position_m: 205631.328, group_id: 114, accuracy_m: 1.17}
  - {position_m: 207435.976, group_id: 115, accuracy_m: 1.17}
  - {position_m: 209240.625, group_id: 116, accuracy_m: 1.17}
  - {position_m: 211045.273, group_id: 117, accuracy_m: 1.17}
  - {position_m: 212849.922, group_id: 118, accuracy_m: 1.17}
  - {position_m: 214654.57, group_id: 119, accuracy_m: 1.17}
  - {position_m: 216459.219, group_id: 120, accuracy_m: 1.17}
  - {position_m: 218263.867, group_id: 121, accuracy_m: 1.17}
  - {position_m: 220068.516, group_id: 122, accuracy_m: 1.17}
  - {position_m: 221873.164, group_id: 123, accuracy_m: 1.17}
  - {position_m: 223677.813, group_id: 124, accuracy_m: 1.17}
  - {position_m: 225482.461, group_id: 125, accuracy_m: 1.17}
  - {position_m: 227287.11, group_id: 126, accuracy_m: 1.17}
  - {position_m: 229091.758, group_id: 127, accuracy_m: 1.17}
  - {position_m: 230896.407, group_id: 128, accuracy_m: 1.17}
  - {position_m: 232701.055, group_id: 129, accuracy_m: 1.17}
  - {position_m: 234505.704, group_id: 130, accuracy_m: 1.17}
  - {position_m: 236310.352, group_id: 131, accuracy_m: 1.17}
  - {position_m: 238115.001, group_id: 132, accuracy_m: 1.17}
  - {position_m: 239919.649, group_id: 133, accuracy_m: 1.17}
  - {position_m: 241724.298, group_id: 134, accuracy_m: 1.17}
  - {position_m: 243528.946, group_id: 135, accuracy_m: 1.17}
  - {position_m: 245333.595, group_id: 136, accuracy_m: 1.17}
  - {position_m: 247138.243, group_id: 137, accuracy_m: 1.17}
  - {position_m: 248942.892, group_id: 138, accuracy_m: 1.17}
  - {position_m: 250747.54, group_id: 139, accuracy_m: 1.17}
  - {position_m: 252552.189, group_id: 140, accuracy_m: 1.17}
  - {position_m: 254356.837, group_id: 141, accuracy_m: 1.17}
  - {position_m: 256161.486, group_id: 142, accuracy_m: 1.17}
  - {position_m: 257966.134, group_id: 143, accuracy_m: 1.17}
  - {position_m: 259770.783, group_id: 144, accuracy_m: 1.17}
  - {position_m: 261575.431, group_id: 145, accuracy_m: 1.17}
  - {position_m: 263380.08, group_id: 146, accuracy_m: 1.17}
  - {position_m: 265184.728, group_id: 147, accuracy_m: 1.17}
  - {position_m: 266989.377, group_id: 148, accuracy_m: 1.17}
  - {position_m: 268794.025, group_id: 149, accuracy_m: 1.17}
  - {position_m: 270598.674, group_id: 150, accuracy_m: 1.17}
  - {position_m: 272403.322, group_id: 151, accuracy_m: 1.17}
  - {position_m: 274207.971, group_id: 152, accuracy_m: 1.17}
  - {position_m: 276012.619, group_id: 153, accuracy_m: 1.17}
  - {position_m: 277817.268, group_id: 154, accuracy_m: 1.17}
  - {position_m: 279621.916, group_id: 155, accuracy_m: 1.17}
  - {position_m: 281426.565, group_id: 156, accuracy_m: 1.17}
  - {position_m: 283231.213, group_id: 157, accuracy_m: 1.17}
  - {position_m: 285035.862, group_id: 158, accuracy_m: 1.17}
  - {position_m: 286840.51, group_id: 159, accuracy_m: 1.17}
  - {position_m: 288645.159, group_id: 160, accuracy_m: 1.17}
  - {position_m: 290449.807, group_id: 161, accuracy_m: 1.17}
  - {position_m: 292254.456, group_id: 162, accuracy_m: 1.17}
  - {position_m: 294059.104, group_id: 163, accuracy_m: 1.17}
  - {position_m: 295863.753, group_id: 164, accuracy_m: 1.17}
  - {position_m: 297668.401, group_id: 165, accuracy_m: 1.17}
  - {position_m: 299473.05, group_id: 166, accuracy_m: 1.17}
  - {position_m: 301277.698, group_id: 167, accuracy_m: 1.17}
  - {position_m: 303082.347, group_id: 168, accuracy_m: 1.17}
  - {position_m: 304886.995, group_id: 169, accuracy_m: 1.17}
  - {position_m: 306691.644, group_id: 170, accuracy_m: 1.17}
  - {position_m: 308496.292, group_id: 171, accuracy_m: 1.17}
  - {position_m: 310300.941, group_id: 172, accuracy_m: 1.17}
  - {position_m: 312105.589, group_id: 173, accuracy_m: 1.17}
  - {position_m: 313910.238, group_id: 174, accuracy_m: 1.17}
  - {position_m: 315714.886, group_id: 175, accuracy_m: 1.17}
  - {position_m: 317519.535, group_id: 176, accuracy_m: 1.17}
  - {position_m: 319324.183, group_id: 177, accuracy_m: 1.17}
  - {position_m: 321128.832, group_id: 178, accuracy_m: 1.17}
  - {position_m: 322933.48, group_id: 179, accuracy_m: 1.17}
  - {position_m: 324738.129, group_id: 180, accuracy_m: 1.17}
  - {position_m: 326542.777, group_id: 181, accuracy_m: 1.17}
  - {position_m: 328347.426, group_id: 182, accuracy_m: 1.17}
  - {position_m: 330152.074, group_id: 183, accuracy_m: 1.17}
  - {position_m: 331956.723, group_id: 184, accuracy_m: 1.17}
  - {position_m: 333761.371, group_id: 185, accuracy_m: 1.17}
  - {position_m: 335566.02, group_id: 186, accuracy_m: 1.17}
  - {position_m: 337370.668, group_id: 187, accuracy_m: 1.17}
  - {position_m: 339175.317, group_id: 188, accuracy_m: 1.17}
  - {position_m: 340979.965, group_id: 189, accuracy_m: 1.17}
  - {position_m: 342784.614, group_id: 190, accuracy_m: 1.17}
  - {position_m: 344589.262, group_id: 191, accuracy_m: 1.17}
  - {position_m: 346393.911, group_id: 192, accuracy_m: 1.17}
  - {position_m: 348198.559, group_id: 193, accuracy_m: 1.17}
  - {position_m: 350003.208, group_id: 194, accuracy_m: 1.17}
  - {position_m: 351807.856, group_id: 195, accuracy_m: 1.17}
  - {position_m: 353612.505, group_id: 196, accuracy_m: 1.17}
  - {position_m: 355417.153, group_id: 197, accuracy_m: 1.17}
  - {position_m: 357221.802, group_id: 198, accuracy_m: 1.17}
  - {position_m: 359026.45, group_id: 199, accuracy_m: 1.17}
  - {position_m: 360831.099, group_id: 200, accuracy_m: 1.17}
  - {position_m: 362635.747, group_id: 201, accuracy_m: 1.17}
  - {position_m: 364440.396, group_id: 202, accuracy_m: 1.17}
  - {position_m: 366245.044, group_id: 203, accuracy_m: 1.17}
  - {position_m: 368049.693, group_id: 204, accuracy_m: 1.17}
  - {position_m: 369854.341, group_id: 205, accuracy_m: 1.17}
  - {position_m: 371658.99, group_id: 206, accuracy_m: 1.17}
  - {position_m: 373463.638, group_id: 207, accuracy_m: 1.17}
  - {position_m: 375268.287, group_id: 208, accuracy_m: 1.17}
  - {position_m: 377072.935, group_id: 209, accuracy_m: 1.17}
  - {position_m: 378877.584, group_id: 210, accuracy_m: 1.17}
  - {position_m: 380682.232, group_id: 211, accuracy_m: 1.17}
  - {position_m: 382486.881, group_id: 212, accuracy_m: 1.17}
  - {position_m: 384291.529, group_id: 213, accuracy_m: 1.17}
  - {position_m: 386096.178, group_id: 214, accuracy_m: 1.17}
  - {position_m: 387900.826, group_id: 215, accuracy_m: 1.17}
  - {position_m: 389705.475, group_id: 216, accuracy_m: 1.17}
  - {position_m: 391510.123, group_id: 217, accuracy_m: 1.17}
  - {position_m: 393314.772, group_id: 218, accuracy_m: 1.17}
  - {position_m: 395119.42, group_id: 219, accuracy_m: 1.17}
  - {position_m: 396924.069, group_id: 220, accuracy_m: 1.17}
  - {position_m: 398728.717, group_id: 221, accuracy_m: 1.17}
  - {position_m: 400533.366, group_id: 222, accuracy_m: 1.17}
  - {position_m: 402338.014, group_id: 223, accuracy_m: 1.17}
  - {position_m: 404142.663, group_id: 224, accuracy_m: 1.17}
  - {position_m: 405947.311, group_id: 225, accuracy_m: 1.17}
  - {position_m: 407751.96, group_id: 226, accuracy_m: 1.17}
  - {position_m: 409556.608, group_id: 227, accuracy_m: 1.17}
  - {position_m: 411361.257, group_id: 228, accuracy_m: 1.17}
  - {position_m: 413165.905, group_id: 229, accuracy_m: 1.17}
  - {position_m: 414970.554, group_id: 230, accuracy_m: 1.17}
  - {position_m: 416775.202, group_id: 231, accuracy_m: 1.17}
  - {position_m: 418579.851, group_id: 232, accuracy_m: 1.17}
  - {position_m: 420384.499, group_id: 233, accuracy_m: 1.17}
  - {position_m: 422189.148, group_id: 234, accuracy_m: 1.17}
  - {position_m: 423993.796, group_id: 235, accuracy_m: 1.17}
  - {position_m: 425798.445, group_id: 236, accuracy_m: 1.17}
  - {position_m: 426201.555, group_id: 237, accuracy_m: 1.17}
  - {position_m: 428006.204, group_id: 238, accuracy_m: 1.17}
  - {position_m: 429810.852, group_id: 239, accuracy_m: 1.17}
  - {position_m: 431615.501, group_id: 240, accuracy_m: 1.17}
  - {position_m: 433420.149, group_id: 241, accuracy_m: 1.17}
  - {position_m: 435224.798, group_id: 242, accuracy_m: 1.17}
  - {position_m: 437029.446, group_id: 243, accuracy_m: 1.17}
  - {position_m: 438834.095, group_id: 244, accuracy_m: 1.17}
  - {position_m: 440638.743, group_id: 245, accuracy_m: 1.17}
  - {position_m: 442443.392, group_id: 246, accuracy_m: 1.17}
  - {position_m: 444248.04, group_id: 247, accuracy_m: 1.17}
  - {position_m: 446052.689, group_id: 248, accuracy_m: 1.17}
  - {position_m: 447857.337, group_id: 249, accuracy_m: 1.17}
  - {position_m: 449661.986, group_id: 250, accuracy_m: 1.17}
  - {position_m: 451466.634, group_id: 251, accuracy_m: 1.17}
  - {position_m: 453271.283, group_id: 252, accuracy_m: 1.17}
  - {position_m: 455075.931, group_id: 253, accuracy_m: 1.17}
  - {position_m: 456880.58, group_id: 254, accuracy_m: 1.17}
  - {position_m: 458685.228, group_id: 255, accuracy_m: 1.17}
  - {position_m: 460489.877, group_id: 256, accuracy_m: 1.17}
  - {position_m: 462294.525, group_id: 257, accuracy_m: 1.17}
  - {position_m: 464099.174, group_id: 258, accuracy_m: 1.17}
  - {position_m: 465903.822, group_id: 259, accuracy_m: 1.17}
  - {position_m: 467708.471, group_id: 260, accuracy_m: 1.17}
  - {position_m: 469513.119, group_id: 261, accuracy_m: 1.17}
  - {position_m: 471317.768, group_id: 262, accuracy_m: 1.17}
  - {position_m: 473122.416, group_id: 263, accuracy_m: 1.17}
  - {position_m: 474927.065, group_id: 264, accuracy_m: 1.17}
  - {position_m: 476731.713, group_id: 265, accuracy_m: 1.17}
  - {position_m: 478536.362, group_id: 266, accuracy_m: 1.17}
  - {position_m: 480341.01, group_id: 267, accuracy_m: 1.17}
  - {position_m: 482145.659, group_id: 268, accuracy_m: 1.17}
  - {position_m: 483950.307, group_id: 269, accuracy_m: 1.17}
  - {position_m: 485754.956, group_id: 270, accuracy_m: 1.17}
  - {position_m: 487559.604, group_id: 271, accuracy_m: 1.17}
  - {position_m: 489364.253, group_id: 272, accuracy_m: 1.17}
  - {position_m: 491168.901, group_id: 273, accuracy_m: 1.17}
  - {position_m: 492973.55, group_id: 274, accuracy_m: 1.17}
  - {position_m: 494778.198, group_id: 275, accuracy_m: 1.17}
  - {position_m: 496582.847, group_id: 276, accuracy_m: 1.17}
  - {position_m: 498387.495, group_id: 277, accuracy_m: 1.17}
  - {position_m: 500192.144, group_id: 278, accuracy_m: 1.17}
  - {position_m: 501996.792, group_id: 279, accuracy_m: 1.17}
  - {position_m: 503801.441, group_id: 280, accuracy_m: 1.17}
  - {position_m: 505606.089, group_id: 281, accuracy_m: 1.17}
  - {position_m: 507410.738, group_id: 282, accuracy_m: 1.17}
  - {position_m: 509215.386, group_id: 283, accuracy_m: 1.17}
  - {position_m: 511020.035, group_id: 284, accuracy_m: 1.17}
  - {position_m: 512824.683, group_id: 285, accuracy_m: 1.17}
  - {position_m: 514629.332, group_id: 286, accuracy_m: 1.17}
  - {position_m: 516433.98, group_id: 287, accuracy_m: 1.17}
  - {position_m: 518238.629, group_id: 288, accuracy_m: 1.17}
  - {position_m: 520043.277, group_id: 289, accuracy_m: 1.17}
  - {position_m: 521847.926, group_id: 290, accuracy_m: 1.17}
  - {position_m: 523652.574, group_id: 291, accuracy_m: 1.17}
  - {position_m: 525457.223, group_id: 292, accuracy_m: 1.17}
  - {position_m: 527261.871, group_id: 293, accuracy_m: 1.17}
  - {position_m: 529066.52, group_id: 294, accuracy_m: 1.17}
  - {position_m: 530871.168, group_id: 295, accuracy_m: 1.17}
  - {position_m: 532675.817, group_id: 296, accuracy_m: 1.17}
  - {position_m: 534480.465, group_id: 297, accuracy_m: 1.17}
  - {position_m: 536285.114, group_id: 298, accuracy_m: 1.17}
  - {position_m: 538089.762, group_id: 299, accuracy_m: 1.17}
  - {position_m: 539894.411, group_id: 300, accuracy_m: 1.17}
  - {position_m: 541699.059, group_id: 301, accuracy_m: 1.17}
  - {position_m: 543503.708, group_id: 302, accuracy_m: 1.17}
  - {position_m: 545308.356, group_id: 303, accuracy_m: 1.17}
  - {position_m: 547113.005, group_id: 304, accuracy_m: 1.17}
  - {position_m: 548917.653, group_id: 305, accuracy_m: 1.17}
  - {position_m: 550722.302, group_id: 306, accuracy_m: 1.17}
  - {position_m: 552526.95, group_id: 307, accuracy_m: 1.17}
  - {position_m: 554331.599, group_id: 308, accuracy_m: 1.17}
  - {position_m: 556136.247, group_id: 309, accuracy_m: 1.17}
  - {position_m: 557940.896, group_id: 310, accuracy_m: 1.17}
  - {position_m: 559745.544, group_id: 311, accuracy_m: 1.17}
  - {position_m: 561550.193, group_id: 312, accuracy_m: 1.17}
  - {position_m: 563354.841, group_id: 313, accuracy_m: 1.17}
  - {position_m: 565159.49, group_id: 314, accuracy_m: 1.17}
  - {position_m: 566964.138, group_id: 315, accuracy_m: 1.17}
  - {position_m: 568768.787, group_id: 316, accuracy_m: 1.17}
  - {position_m: 570573.435, group_id: 317, accuracy_m: 1.17}
  - {position_m: 572378.084, group_id: 318, accuracy_m: 1.17}
  - {position_m: 574182.732, group_id: 319, accuracy_m: 1.17}
  - {position_m: 575987.381, group_id: 320, accuracy_m: 1.17}
  - {position_m: 577792.029, group_id: 321, accuracy_m: 1.17}
  - {position_m: 579596.678, group_id: 322, accuracy_m: 1.17}
  - {position_m: 581401.326, group_id: 323, accuracy_m: 1.17}
  - {position_m: 583205.975, group_id: 324, accuracy_m: 1.17}
  - {position_m: 585010.623, group_id: 325, accuracy_m: 1.17}
  - {position_m: 586815.272, group_id: 326, accuracy_m: 1.17}
  - {position_m: 588619.92, group_id: 327, accuracy_m: 1.17}
  - {position_m: 590424.569, group_id: 328, accuracy_m: 1.17}
  - {position_m: 592229.217, group_id: 329, accuracy_m: 1.17}
  - {position_m: 594033.866, group_id: 330, accuracy_m: 1.17}
  - {position_m: 595838.514, group_id: 331, accuracy_m: 1.17}
  - {position_m: 597643.163, group_id: 332, accuracy_m: 1.17}
  - {position_m: 599447.811, group_id: 333, accuracy_m: 1.17}
  - {position_m: 601252.46, group_id: 334, accuracy_m: 1.17}
  - {position_m: 603057.108, group_id: 335, accuracy_m: 1.17}
  - {position_m: 604861.757, group_id: 336, accuracy_m: 1.17}
  - {position_m: 606666.405, group_id: 337, accuracy_m: 1.17}
  - {position_m: 608471.054, group_id: 338, accuracy_m: 1.17}
  - {position_m: 610275.702, group_id: 339, accuracy_m: 1.17}
  - {position_m: 612080.351, group_id: 340, accuracy_m: 1.17}
  - {position_m: 613884.999, group_id: 341, accuracy_m: 1.17}
  - {position_m: 615689.648, group_id: 342, accuracy_m: 1.17}
  - {position_m: 617494.296, group_id: 343, accuracy_m: 1.17}
  - {position_m: 619298.945, group_id: 344, accuracy_m: 1.17}
  - {position_m: 621103.593, group_id: 345, accuracy_m: 1.17}
  - {position_m: 622908.242, group_id: 346, accuracy_m: 1.17}
  - {position_m: 624712.89, group_id: 347, accuracy_m: 1.17}
  - {position_m: 626517.539, group_id: 348, accuracy_m: 1.17}
  - {position_m: 628322.187, group_id: 349, accuracy_m: 1.17}
  - {position_m: 630126.836, group_id: 350, accuracy_m: 1.17}
  - {position_m: 631931.484, group_id: 351, accuracy_m: 1.17}
  - {position_m: 633736.133, group_id: 352, accuracy_m: 1.17}
  - {position_m: 635540.781, group_id: 353, accuracy_m: 1.17}
  - {position_m: 637345.43, group_id: 354, accuracy_m: 1.17}
  - {position_m: 639150.078, group_id: 355, accuracy_m: 1.17}
  - {position_m: 640954.727, group_id: 356, accuracy_m: 1.17}
  - {position_m: 642759.375, group_id: 357, accuracy_m: 1.17}
  - {position_m: 644564.024, group_id: 358, accuracy_m: 1.17}
  - {position_m: 646368.672, group_id: 359, accuracy_m: 1.17}
  - {position_m: 648173.321, group_id: 360, accuracy_m: 1.17}
  - {position_m: 649977.969, group_id: 361, accuracy_m: 1.17}
  - {position_m: 651782.618, group_id: 362, accuracy_m: 1.17}
  - {position_m: 653587.266, group_id: 363, accuracy_m: 1.17}
  - {position_m: 655391.914, group_id: 364, accuracy_m: 1.17}
  - {position_m: 657196.563, group_id: 365, accuracy_m: 1.17}
  - {position_m: 659001.211, group_id: 366, accuracy_m: 1.17}
  - {position_m: 660805.86, group_id: 367, accuracy_m: 1.17}
  - {position_m: 662610.508, group_id: 368, accuracy_m: 1.17}
  - {position_m: 664415.157, group_id: 369, accuracy_m: 1.17}
  - {position_m: 666219.805, group_id: 370, accuracy_m: 1.17}
  - {position_m: 668024.454, group_id: 371, accuracy_m: 1.17}
  - {position_m: 669829.102, group_id: 372, accuracy_m: 1.17}
  - {position_m: 671633.751, group_id: 373, accuracy_m: 1.17}
  - {position_m: 673438.399, group_id: 374, accuracy_m: 1.17}
  - {position_m: 675243.048, group_id: 375, accuracy_m: 1.17}
  - {position_m: 677047.696, group_id: 376, accuracy_m: 1.17}
  - {position_m: 678852.345, group_id: 377, accuracy_m: 1.17}
  - {position_m: 680656.993, group_id: 378, accuracy_m: 1.17}
  - {position_m: 682461.642, group_id: 379, accuracy_m: 1.17}
  - {position_m: 684266.29, group_id: 380, accuracy_m: 1.17}
  - {position_m: 686070.939, group_id: 381, accuracy_m: 1.17}
  - {position_m: 687875.587, group_id: 382, accuracy_m: 1.17}
  - {position_m: 689680.236, group_id: 383, accuracy_m: 1.17}
  - {position_m: 691484.884, group_id: 384, accuracy_m: 1.17}
  - {position_m: 693289.533, group_id: 385, accuracy_m: 1.17}
  - {position_m: 695094.181, group_id: 386, accuracy_m: 1.17}
  - {position_m: 696898.83, group_id: 387, accuracy_m: 1.17}
  - {position_m: 698703.478, group_id: 388, accuracy_m: 1.17}
  - {position_m: 700508.127, group_id: 389, accuracy_m: 1.17}
  - {position_m: 702312.775, group_id: 390, accuracy_m: 1.17}
  - {position_m: 704117.424, group_id: 391, accuracy_m: 1.17}
  - {position_m: 705922.072, group_id: 392, accuracy_m: 1.17}
  - {position_m: 707726.721, group_id: 393, accuracy_m: 1.17}
  - {position_m: 709531.369, group_id: 394, accuracy_m: 1.17}
  - {position_m: 711336.018, group_id: 395, accuracy_m: 1.17}
  - {position_m: 713140.666, group_id: 396, accuracy_m: 1.17}
  - {position_m: 714945.315, group_id: 397, accuracy_m: 1.17}
  - {position_m: 716749.963, group_id: 398, accuracy_m: 1.17}
  - {position_m: 718554.612, group_id: 399, accuracy_m: 1.17}
  - {position_m: 720359.26, group_id: 400, accuracy_m: 1.17}
  - {position_m: 722163.909, group_id: 401, accuracy_m: 1.17}
  - {position_m: 723968.557, group_id: 402, accuracy_m: 1.17}
  - {position_m: 725773.206, group_id: 403, accuracy_m: 1.17}
  - {position_m: 727577.854, group_id: 404, accuracy_m: 1.17}
  - {position_m: 729382.503, group_id: 405, accuracy_m: 1.17}
  - {position_m: 731187.151, group_id: 406, accuracy_m: 1.17}
  - {position_m: 732991.8, group_id: 407, accuracy_m: 1.17}
  - {position_m: 734796.448, group_id: 408, accuracy_m: 1.17}
  - {position_m: 736601.097, group_id: 409, accuracy_m: 1.17}
  - {position_m: 738405.745, group_id: 410, accuracy_m: 1.17}
  - {position_m: 740210.394, group_id: 411, accuracy_m: 1.17}
  - {position_m: 742015.042, group_id: 412, accuracy_m: 1.17}
  - {position_m: 743819.691, group_id: 413, accuracy_m: 1.17}
  - {position_m: 745624.339, group_id: 414, accuracy_m: 1.17}
  - {position_m: 747428.988, group_id: 415, accuracy_m: 1.17}
  - {position_m: 749233.636, group_id: 416, accuracy_m: 1.17}
  - {position_m: 751038.285, group_id: 417, accuracy_m: 1.17}
  - {position_m: 752842.933, group_id: 418, accuracy_m: 1.17}
  - {position_m: 754647.582, group_id: 419, accuracy_m: 1.17}
  - {position_m: 756452.23, group_id: 420, accuracy_m: 1.17}
  - {position_m: 758256.879, group_id: 421, accuracy_m: 1.17}
  - {position_m: 760061.527, group_id: 422, accuracy_m: 1.17}
  - {position_m: 761866.176, group_id: 423, accuracy_m: 1.17}
  - {position_m: 763670.824, group_id: 424, accuracy_m: 1.17}
  - {position_m: 765475.473, group_id: 425, accuracy_m: 1.17}
  - {position_m: 767280.121, group_id: 426, accuracy_m: 1.17}
  - {position_m: 769084.77, group_id: 427, accuracy_m: 1.17}
  - {position_m: 770889.418, group_id: 428, accuracy_m: 1.17}
  - {position_m: 772694.067, group_id: 429, accuracy_m: 1.17}
  - {position_m: 774498.715, group_id: 430, accuracy_m: 1.17}
  - {position_m: 776303.364, group_id: 431, accuracy_m: 1.17}
  - {position_m: 778108.012, group_id: 432, accuracy_m: 1.17}
  - {position_m: 779912.661, group_id: 433, accuracy_m: 1.17}
  - {position_m: 781717.309, group_id: 434, accuracy_m: 1.17}
  - {position_m: 783521.958, group_id: 435, accuracy_m: 1.17}
  - {position_m: 785326.606, group_id: 436, accuracy_m: 1.17}
  - {position_m: 787131.255, group_id: 437, accuracy_m: 1.17}
  - {position_m: 788935.903, group_id: 438, accuracy_m: 1.17}
  - {position_m: 790740.552, group_id: 439, accuracy_m: 1.17}
  - {position_m: 792545.2, group_id: 440, accuracy_m: 1.17}
  - {position_m: 794349.849, group_id: 441, accuracy_m: 1.17}
  - {position_m: 796154.497, group_id: 442, accuracy_m: 1.17}
  - {position_m: 797959.146, group_id: 443, accuracy_m: 1.17}
  - {position_m: 799763.794, group_id: 444, accuracy_m: 1.17}
  - {position_m: 801568.443, group_id: 445, accuracy_m: 1.17}
  - {position_m: 803373.091, group_id: 446, accuracy_m: 1.17}
  - {position_m: 805177.74, group_id: 447, accuracy_m: 1.17}
  - {position_m: 806982.388, group_id: 448, accuracy_m: 1.17}
  - {position_m: 808787.037, group_id: 449, accuracy_m: 1.17}
  - {position_m: 810591.685, group_id: 450, accuracy_m: 1.17}
  - {position_m: 812396.334, group_id: 451, accuracy_m: 1.17}
  - {position_m: 814200.982, group_id: 452, accuracy_m: 1.17}
  - {position_m: 816005.631, group_id: 453, accuracy_m: 1.17}
  - {position_m: 817810.279, group_id: 454, accuracy_m: 1.17}
  - {position_m: 819614.928, group_id: 455, accuracy_m: 1.17}
  - {position_m: 821419.576, group_id: 456, accuracy_m: 1.17}
  - {position_m: 823224.225, group_id: 457, accuracy_m: 1.17}
  - {position_m: 825028.873, group_id: 458, accuracy_m: 1.17}
  - {position_m: 826833.522, group_id: 459, accuracy_m: 1.17}
  - {position_m: 828638.17, group_id: 460, accuracy_m: 1.17}
  - {position_m: 830442.819, group_id: 461, accuracy_m: 1.17}
  - {position_m: 832247.467, group_id: 462, accuracy_m: 1.17}
  - {position_m: 834052.116, group_id: 463, accuracy_m: 1.17}
  - {position_m: 835856.764, group_id: 464, accuracy_m: 1.17}
  - {position_m: 837661.413, group_id: 465, accuracy_m: 1.17}
  - {position_m: 839466.061, group_id: 466, accuracy_m: 1.17}
  - {position_m: 841270.71, group_id: 467, accuracy_m: 1.17}
  - {position_m: 843075.358, group_id: 468, accuracy_m: 1.17}
  - {position_m: 844880.007, group_id: 469, accuracy_m: 1.17}
  - {position_m: 846684.655, group_id: 470, accuracy_m: 1.17}
  - {position_m: 848489.304, group_id: 471, accuracy_m: 1.17}
  - {position_m: 850293.952, group_id: 472, accuracy_m: 1.17}
  radar_surface:
  - {from_m: 0.0, surface: water}
  - {from_m: 426828.9, surface: water}
driver:
  initial_speed_kmh: 69.1
  initial_position_m: 426000.0
  phases:
  - mode: reversal
    until: {standstill: true}
  - mode: cruise
    until: {duration_s: 63.73}
  - mode: traction
    effort: 0.532
    until: {duration_s: 80.392}
  - mode: coast
    until: {duration_s: 87.61}
sensors:
  tachometers:
  - {wheelset: 2, pulses_per_rev: 268, tooth_error_sigma_rad: 0.00297}
  - {wheelset: 3, pulses_per_rev: 268, tooth_error_sigma_rad: 0.00297}
  imu: {latency_s: 0.0153, accel_noise_density_mps2_per_rthz: 0.001176, accel_bias_turn_on_sigma_mps2: 0.08795,
    accel_bias_random_walk_mps2_per_rts: 0.0002507, gyro_noise_density_rps_per_rthz: 0.0004981, gyro_bias_turn_on_sigma_rps: 0.002809,
    gyro_bias_random_walk_rps_per_rts: 9.568e-05}
  radar: {rate_hz: 47.54, mounting_pitch_error_rad: 0.007656, noise_floor_mps: 0.07372, noise_fraction: 0.0006472,
    min_speed_mps: 0.6247, latency_s: 0.03761, dual_beam: true}
  gnss: {}
firmware:
  cycle_ms: 5.0
  algorithms: [scmt, ins_git]
  wheel_diameter_m: 0.89075
  wheel_diameter_tolerance: 0.175
  timer_start_us: 2104125250
