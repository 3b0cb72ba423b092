-- Dirt road, 2.2 km: stand-in for the thesis's Gerotek gravel track (§5.3),
-- which was the mean of the left and right tracks of a measured 2.2 km road
-- with long wavelengths and large amplitudes (big pitch, large suspension
-- travel). The measured profile is not available, so this is synthesised: an
-- ISO 8608 random road between classes D and E (G_d(n0) = 2048e-6 m^3, the
-- D/E class boundary), 0.01-4 cycle/m, 50 mm grid, phases from seed 2200
-- (deterministic on every platform), 5 m fades at both ends of the random
-- section, 10 m level lead-in and 20 m level run-out. Its height standard
-- deviation is about 46 mm (docs/theory/ride-comfort.md's formula).
return vs.route.iso8608{ gd = 2048e-6, length = 2200, dx = 0.05, seed = 2200,
                         n_min = 0.01, n_max = 4, fade = 5, lead_in = 10, run_out = 20 }
