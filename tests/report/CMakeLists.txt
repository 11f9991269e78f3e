# report.html: escaping, base64, self-containedness.
tumbledock_add_test(report_html_test SOURCES html_report_test.cpp DEPS tumbledock::report)
