# The dpmsr command.
