"""In-silico participants: virtual singers made of the simulator and an auditory pitch
controller perform the experiment (:mod:`.controller`, :mod:`.singer`, :mod:`.stage`)."""
