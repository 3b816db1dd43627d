// Cost-model constants, measured on gap8-emu. Regenerate with:
//   autotiler calibrate --plans 4 (gap8-emu, 16 runs, 176 samples)
// Included by cost_model.cc inside a function that fills CostTable t.
t.source = "autotiler calibrate --plans 4 (gap8-emu, 16 runs, 176 samples)";
t.dma_setup = 158.827;
t.dma_per_byte = 0.122768;
t.dma_per_line = 0.0759;
t.fork = 0;
t.step = 297.457;
t.conv = {
    {5, 2, true, Mode::kPerInputChannel, 0, 0.199855, 4.99639, 4.99639, 53.8201, 19.9855, 0},
    {3, 1, false, Mode::kPerInputChannel, 3556.99, 0.547221, 39.9736, 4.92498, 13.5554, 0, 0.0884982},
    {3, 2, false, Mode::kPerInputChannel, 3311.22, 0.520099, 45.6795, 4.6809, 20.5577, 0, 0},
    {1, 2, false, Mode::kPerInputChannel, 5539.37, 0.0565912, 17.0453, 0.0565911, 40.803, 0, 0.0565911},
    {1, 1, false, Mode::kPerInputChannel, 1599, 1.21014, 22.9444, 1.21014, 20.3533, 0, 0.538534},
    {5, 1, false, Mode::kPerInputChannel, 6504.71, 3.66491, 69.0317, 91.6228, 2.41879, 0, 0},
    {5, 2, true, Mode::kInt32, 0, 0.199821, 4.99552, 4.99552, 53.7658, 19.9821, 0},
    {3, 1, false, Mode::kInt32, 1911.8, 0.246864, 20.3225, 2.22177, 0, 0, 0.358582},
    {3, 2, false, Mode::kInt32, 0, 0.150728, 42.0374, 1.35655, 4.93681, 0, 0.363283},
    {1, 2, false, Mode::kInt32, 0, 0, 0, 0, 7.72587, 0, 1.24855},
    {1, 1, false, Mode::kInt32, 0, 0, 29.4474, 0, 6.28254, 0, 0.744751},
    {5, 1, false, Mode::kInt32, 281.493, 0.0346334, 20.5328, 0.865834, 57.8837, 0, 0.339442},
};
t.pool_fixed = 162.559;
t.pool_per_out = 82.2835;
t.relu_fixed = 215.7;
t.relu_per_elem = 12.5009;
t.add_fixed = 215.5;
t.add_per_elem = 19.6302;
t.linear_fixed = 112.05;
t.linear_per_mac = 10.7083;
t.linear_per_out = 112.05;
t.l3_setup = 382.332;
t.l3_per_byte = 0.150614;
