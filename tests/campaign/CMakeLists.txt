# tools/oa-campaign (label campaign): repeatability on the local cluster, a real two-worker
# cluster, resume after an interrupt, bad specs, the report in headless Chromium. Small counts
# and the geometric camera keep each short. Uses Debian's python (dask.distributed).
if(NOT TARGET oa-sil)
	return()
endif()
set(py /usr/bin/python3)
set(check ${CMAKE_CURRENT_SOURCE_DIR}/check_campaign.py)
set(tool ${PROJECT_SOURCE_DIR}/tools/oa-campaign)
set(out ${CMAKE_CURRENT_BINARY_DIR}/out)
foreach(mode repeat cluster resume badspec report)
	add_test(NAME campaign_${mode}
		 COMMAND ${py} ${check} ${mode} --tool ${tool} --oa-sil $<TARGET_FILE:oa-sil>
			 --out ${out})
	set_tests_properties(campaign_${mode} PROPERTIES LABELS campaign TIMEOUT 900)
endforeach()
# the report test reads the repeat campaign's folder; the screenshot stays in ${out}
set_tests_properties(campaign_repeat PROPERTIES FIXTURES_SETUP campaign_report_dir)
set_tests_properties(campaign_report PROPERTIES FIXTURES_REQUIRED campaign_report_dir)
# two campaigns on two cores at once would only slow both
set_tests_properties(campaign_repeat campaign_cluster campaign_resume PROPERTIES
		     RESOURCE_LOCK campaign_cpu)
