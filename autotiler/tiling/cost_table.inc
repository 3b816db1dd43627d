// Cost-model constants, measured on gap8-emu. Regenerate with:
//   autotiler calibrate --plans 4 --rounds 3 --graph graphs/dronet.yaml (gap8-emu, 36 runs, 494 samples)
// Included by cost_model.cc inside a function that fills CostTable t.
t.source = "autotiler calibrate --plans 4 --rounds 3 --graph graphs/dronet.yaml (gap8-emu, 36 runs, 494 samples)";
t.dma_setup = 198.505;
t.dma_per_byte = 0.122768;
t.dma_per_line = 0.0759;
t.fork = 0;
t.step = 167.442;
t.conv = {
    {5, 2, true, Mode::kPerInputChannel, 0, 0.0383412, 0.958531, 0.958531, 54.0551, 3.83412, 0.0383412},
    {3, 1, false, Mode::kPerInputChannel, 5589.19, 0.582365, 3.06112, 5.24129, 0, 0, 0},
    {3, 2, false, Mode::kPerInputChannel, 0, 0, 4.15349, 0, 0, 0, 1.26377},
    {1, 2, false, Mode::kPerInputChannel, 400.867, 1.71698, 11.8443, 1.71698, 0, 0, 0.42031},
    {1, 1, false, Mode::kPerInputChannel, 318, 0.462784, 28.0312, 0.462784, 16.5033, 0, 0.889868},
    {5, 1, false, Mode::kPerInputChannel, 14200.9, 3.76587, 0, 94.1467, 0, 0, 0},
    {5, 2, true, Mode::kInt32, 0, 0.0383412, 0.958531, 0.958531, 54.0551, 3.83412, 0.0383412},
    {3, 1, false, Mode::kInt32, 4702.96, 0.381033, 0, 3.4293, 0, 0, 0.0594577},
    {3, 2, false, Mode::kInt32, 3952.1, 0, 0, 0, 0, 0, 0.850239},
    {1, 2, false, Mode::kInt32, 4743.87, 0, 3.69214, 0, 4.01043, 0, 0.0985156},
    {1, 1, false, Mode::kInt32, 0, 0, 14.0146, 0, 13.1771, 0, 0.13464},
    {5, 1, false, Mode::kInt32, 1751.47, 0.25462, 16.2659, 6.36551, 0, 0, 0.25462},
};
t.pool_fixed = 206.425;
t.pool_per_out = 81.1656;
t.relu_fixed = 118.434;
t.relu_per_elem = 1.79838;
t.add_fixed = 103.966;
t.add_per_elem = 6.88712;
t.linear_fixed = 360.258;
t.linear_per_mac = 9.40748;
t.linear_per_out = 0;
t.l3_setup = 341.925;
t.l3_per_byte = 0.155674;
