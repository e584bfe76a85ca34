CHECKS = {}
def end_of_log(ctx): pass
