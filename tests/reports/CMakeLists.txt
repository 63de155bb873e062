stenomap_test(test_reports
  SOURCES test_base64.cpp test_svg_writer.cpp test_line_plot.cpp test_froc_curve.cpp test_report.cpp test_cli_report.cpp
  LIBS stenomap_reports stenomap_opencv)
