# report.html: escaping, base64, self-containedness.
tumbledock_add_test(report_html_test SOURCES html_report_test.cpp DEPS tumbledock::report)
# Figure scripts: study text reaches gnuplot only as literals (gnuplot is the oracle).
tumbledock_add_test(report_gnuplot_literal_test SOURCES gnuplot_literal_test.cpp DEPS tumbledock::report)
