"""The posebridge daemon: capture, inference, pipeline, CLI, viewer."""
