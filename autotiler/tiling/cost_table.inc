// Cost-model constants, measured on gap8-emu. Regenerate with:
//   autotiler calibrate --plans 4 --rounds 2 --graph graphs/dronet.yaml (gap8-emu, 32 runs, 436 samples)
// Included by cost_model.cc inside a function that fills CostTable t.
t.source = "autotiler calibrate --plans 4 --rounds 2 --graph graphs/dronet.yaml (gap8-emu, 32 runs, 436 samples)";
t.dma_setup = 261.706;
t.dma_per_byte = 0.122768;
t.dma_per_line = 0.0759;
t.fork = 0;
t.step = 0;
t.conv = {
    {5, 2, true, Mode::kPerInputChannel, 0, 0.0359672, 0.899182, 0.899182, 55.8813, 3.59673, 0.0359673},
    {3, 1, false, Mode::kPerInputChannel, 8135.62, 0.687095, 8.32885, 6.18386, 0, 0, 0},
    {3, 2, false, Mode::kPerInputChannel, 4990.18, 0.376143, 16.3696, 3.38529, 0, 0, 0.376143},
    {1, 2, false, Mode::kPerInputChannel, 0, 0, 26.3976, 0, 0, 0, 4.3824},
    {1, 1, false, Mode::kPerInputChannel, 1697, 1.15545, 23.066, 1.15545, 15.7003, 0, 0.249746},
    {5, 1, false, Mode::kPerInputChannel, 6199.62, 5.3227, 70.016, 133.067, 1.62063, 0, 0},
    {5, 2, true, Mode::kInt32, 0, 0.0359672, 0.899182, 0.899182, 55.8813, 3.59673, 0.0359673},
    {3, 1, false, Mode::kInt32, 699.534, 0.0119135, 19.2054, 0.107222, 0, 0, 0.914172},
    {3, 2, false, Mode::kInt32, 456.317, 0, 9.42427, 0, 0, 0, 1.03907},
    {1, 2, false, Mode::kInt32, 4750.9, 0, 1.37652, 0, 2.90717, 0, 0.48235},
    {1, 1, false, Mode::kInt32, 2067.4, 0, 7.83053, 0, 0, 0, 1.27787},
    {5, 1, false, Mode::kInt32, 0, 0, 29.5253, 0, 36.6333, 0, 0.517689},
};
t.pool_fixed = 196.466;
t.pool_per_out = 81.4529;
t.relu_fixed = 297.916;
t.relu_per_elem = 2.09896;
t.add_fixed = 120.801;
t.add_per_elem = 6.85;
t.linear_fixed = 370.767;
t.linear_per_mac = 9.38067;
t.linear_per_out = 0;
t.l3_setup = 342.246;
t.l3_per_byte = 0.155672;
