# The figures' choices that need no X server: ticks, ranges, scale bars, what is left out.
cfear_test(test_plot_scales cfear_vtk)
