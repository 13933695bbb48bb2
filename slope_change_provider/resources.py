"""Where the plugin's files are: icon, help pages, styles and the workflow model."""

import os

PLUGIN_DIR = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
ICON_PATH = os.path.join(PLUGIN_DIR, "resources", "icon.svg")
HELP_DIR = os.path.join(PLUGIN_DIR, "resources", "help")
STYLES_DIR = os.path.join(PLUGIN_DIR, "resources", "styles")
WORKFLOW_MODEL = os.path.join(PLUGIN_DIR, "resources", "models", "slope_change_workflow.model3")
