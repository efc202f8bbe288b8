# Where report and index templates come from (a folder, $OPTILINE_TEMPLATE_DIR or the embedded
# set): used by the report and by batch's index page, so batch needs no report code.
optiline_module(templating DEPS optiline_core optiline_templates)
