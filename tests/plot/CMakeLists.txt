autopath_test(plot_test SOURCES chart_test.cc DEPS autopath::plot autopath::common PkgConfig::CAIRO)
# Where PLplot's device drivers are, for the test that hides the pngcairo device.
pkg_get_variable(AUTOPATH_PLPLOT_DRV_DIR plplot-c++ drvdir)
target_compile_definitions(plot_test PRIVATE AUTOPATH_PLPLOT_DRV_DIR="${AUTOPATH_PLPLOT_DRV_DIR}")
