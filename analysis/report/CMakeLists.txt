# report_parts: rows, figures and number formats the study sections share; report: the whole report.
smcv_library(report_parts SOURCES report_parts.cpp decimation.cpp document.cpp DEPS smcv::analysis_common nlohmann_json::nlohmann_json fmt::fmt)
smcv_library(report SOURCES report.cpp DEPS smcv::report_parts smcv::analysis_common)
