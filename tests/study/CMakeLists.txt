autopath_test(study_test SOURCES study_test.cc DEPS autopath::study autopath::sim autopath::config)
