// Cost-model constants, measured on gap8-emu. Regenerate with:
//   autotiler calibrate --plans 4 (gap8-emu, 16 runs, 176 samples)
// Included by cost_model.cc inside a function that fills CostTable t.
t.source = "autotiler calibrate --plans 4 (gap8-emu, 16 runs, 176 samples)";
t.dma_setup = 266.66;
t.dma_per_byte = 0.122768;
t.dma_per_line = 0.0759;
t.fork = 0;
t.step = 0;
t.conv = {
    {5, 2, true, Mode::kPerInputChannel, 1859.22, 0.429309, 10.7327, 10.7327, 24.148, 42.9309},
    {3, 1, false, Mode::kPerInputChannel, 5857.98, 0.729106, 28.4903, 6.56195, 3.91062, 0},
    {3, 2, false, Mode::kPerInputChannel, 4980.87, 0.707077, 35.138, 6.36369, 10.353, 0},
    {1, 2, false, Mode::kPerInputChannel, 5707.9, 0.832608, 16.1875, 0.832608, 14.8001, 0},
    {1, 1, false, Mode::kPerInputChannel, 8011, 0.0672203, 0.680545, 0.0672203, 74.1597, 0},
    {5, 1, false, Mode::kPerInputChannel, 5494.82, 3.67572, 81.9021, 91.8929, 2.88883, 0},
    {5, 2, true, Mode::kInt32, 1818.82, 0.429455, 10.7364, 10.7364, 24.221, 42.9455},
    {3, 1, false, Mode::kInt32, 5011.91, 0.716228, 0, 6.44605, 0, 0},
    {3, 2, false, Mode::kInt32, 0, 0.48108, 46.2974, 4.32972, 8.00023, 0},
    {1, 2, false, Mode::kInt32, 0, 0, 36.4678, 0, 5.66995, 0},
    {1, 1, false, Mode::kInt32, 1130.33, 1.08354, 32.5651, 1.08354, 3.60292, 0},
    {5, 1, false, Mode::kInt32, 114.987, 0.415848, 28.1609, 10.3962, 28.162, 0},
};
t.pool_fixed = 343.78;
t.pool_per_out = 78.607;
t.relu_fixed = 157.131;
t.relu_per_elem = 12.6006;
t.add_fixed = 224.562;
t.add_per_elem = 19.4908;
t.linear_fixed = 76;
t.linear_per_mac = 11.092;
t.linear_per_out = 76.0001;
t.l3_setup = 382.332;
t.l3_per_byte = 0.150614;
