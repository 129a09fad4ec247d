# The report module (issue 17): a study's StudyResult written as report.html (gnuplot SVG
# figures), results.json, .mat models and CSV series; it computes nothing.
quell_module(report
  SOURCES
    gnuplot.cpp
    plots.cpp
    figure_list.cpp
    signal_labels.cpp
    hardware_loop_json.cpp
    identification_json.cpp
    results_json.cpp
    report_html.cpp
    write_report.cpp
    sweep_report.cpp
  DEPENDS quell::study quell::hardware quell::sweep nlohmann_json::nlohmann_json
  PRIVATE quell::io)
