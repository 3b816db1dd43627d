// Cost-model constants, measured on gap8-emu. Regenerate with:
//   autotiler calibrate --plans 4 --rounds 2 --graph graphs/dronet.yaml (gap8-emu, 32 runs, 636 samples)
// Included by cost_model.cc inside a function that fills CostTable t.
t.source = "autotiler calibrate --plans 4 --rounds 2 --graph graphs/dronet.yaml (gap8-emu, 32 runs, 636 samples)";
t.dma_setup = 317.068;
t.dma_per_byte = 0.122768;
t.dma_per_line = 0.0759;
t.fork = 0;
t.step = 118;
t.conv = {
    {5, 2, 4, Mode::kPerInputChannel, 0, 0.0341112, 0.85278, 0.85278, 70.211, 3.41112, 0.0341112},
    {3, 1, 2, Mode::kPerInputChannel, 9270.74, 0.486016, 8.94379, 4.37415, 7.84552, 0, 0},
    {3, 2, 2, Mode::kPerInputChannel, 7946.35, 0.503134, 9.24519, 4.52821, 3.98222, 226.987, 0.0138811},
    {1, 2, 3, Mode::kPerInputChannel, 36.7643, 1.23781, 22.1977, 1.23781, 0, 0, 1.12995},
    {1, 1, 3, Mode::kPerInputChannel, 635.64, 0.497563, 28.0868, 0.497563, 17.0616, 0, 0.919796},
    {5, 1, 2, Mode::kPerInputChannel, 4207.41, 3.8517, 80.3772, 96.2925, 0, 13.6539, 0},
    {5, 2, 1, Mode::kPerInputChannel, 845.043, 0, 0, 0, 79.2269, 0, 0},
    {3, 2, 1, Mode::kPerInputChannel, 315.203, 0, 0, 0, 41.942, 13.0965, 1.23622},
    {1, 1, 1, Mode::kPerInputChannel, 1868.23, 0.0473165, 0.0473165, 0.0473165, 103.453, 0, 0.0236582},
    {1, 2, 1, Mode::kPerInputChannel, 3427.62, 0, 0, 0, 31.0426, 0, 0},
    {5, 2, 2, Mode::kPerInputChannel, 8293.07, 0.623163, 26.0863, 15.5791, 3.17698, 0, 0},
    {5, 2, 4, Mode::kInt32, 0, 0.0353161, 0.882905, 0.882905, 68.6517, 3.53162, 0.0353161},
    {3, 1, 1, Mode::kInt32, 2293.06, 0.243171, 54.9619, 2.18854, 10.7063, 0, 0.0382291},
    {3, 2, 1, Mode::kInt32, 3272.12, 0.0272196, 14.114, 0.244978, 13.0098, 24.023, 0.424939},
    {1, 2, 1, Mode::kInt32, 2944.21, 0, 6.85126, 0, 10.1889, 0, 0.0931953},
    {1, 1, 1, Mode::kInt32, 2574.56, 0, 41.5276, 0, 4.01743, 0, 0},
    {5, 1, 1, Mode::kInt32, 0, 0, 54.0139, 0, 27.729, 0, 0.552748},
    {5, 2, 1, Mode::kInt32, 1906.19, 0.0841772, 13.0927, 2.10443, 25.1755, 0, 0.259942},
};
t.pool_fixed = 252.231;
t.pool_per_out = 87.4693;
t.relu_fixed = 356.729;
t.relu_per_elem = 1.67192;
t.add_fixed = 299.971;
t.add_per_elem = 6.58445;
t.linear_fixed = 314.211;
t.linear_per_mac = 10.2059;
t.linear_per_out = 3.72297;
t.l3_setup = 623.85;
t.l3_per_byte = 0.155489;
// int8 rows: fitted by autotiler calibrate --plans 6 --rounds 0 --graph model_original_himax.yaml
// (PULP-DroNet v2 quantised to int8, fused); the rows above are the checked-in calibration.
t.rows["int8 act"] = {421.377, 45.7761};
t.rows["int8 add"] = {335.259, 24.2741};
t.rows["int8 conv hwc 1x1/2"] = {0, 0.893679, 0, 2.64344, 0};
t.rows["int8 conv hwc 3x3/1"] = {10794.4, 0.412823, 0, 0, 0};
t.rows["int8 conv hwc 3x3/2"] = {0, 0.210493, 0, 10.225, 0};
t.rows["int8 conv row 5x5/2"] = {4628.36, 0.331257, 8.28144, 3.9408, 0};
t.rows["int8 copy"] = {0, 0};
t.rows["int8 linear"] = {495.392, 2.7028, 461.858};
t.rows["int8 sigmoid"] = {263.975, 263.975};
