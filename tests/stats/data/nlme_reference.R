# Reference numbers for tests/stats/test_mixed.py, computed with R's nlme.
# Recompute (from the project root):
#   Rscript tests/stats/data/nlme_reference.R tests/stats/data/glides_fixture.csv tests/stats/data/nlme_reference.csv
# (R >= 4.2 and nlme 3.1; Debian: apt-get install -y r-base-core r-cran-nlme)
library(nlme)
args <- commandArgs(trailingOnly = TRUE)
d <- read.csv(args[1], stringsAsFactors = FALSE)
d <- d[d$included == "True", ]
# The paper's coding: vowel [i] = 1, direction rise = 1, speed slow = 1.
d$vowel <- as.numeric(d$vowel == "i")
d$direction <- as.numeric(d$direction == "rise")
d$speed <- as.numeric(d$speed == "slow")
d$subject <- factor(d$subject)
ctrl <- lmeControl(maxIter = 200, msMaxIter = 200, tolerance = 1e-10, msTol = 1e-12)
out <- data.frame(quantity = character(), model = character(), term = character(), value = numeric())
add <- function(q, m, t, v) out <<- rbind(out, data.frame(quantity = q, model = m, term = t, value = v))

fit <- lme(dr ~ vowel + direction + speed, random = ~ 1 | subject, data = d, method = "REML", control = ctrl)
tt <- summary(fit)$tTable
terms <- c("intercept", "vowel", "direction", "speed")
for (k in seq_along(terms)) {
  add("estimate", "additive", terms[k], tt[k, "Value"])
  add("std_error", "additive", terms[k], tt[k, "Std.Error"])
  add("df", "additive", terms[k], tt[k, "DF"])
  add("t_value", "additive", terms[k], tt[k, "t-value"])
  add("p_value", "additive", terms[k], tt[k, "p-value"])
}
add("reml_logLik", "additive", "", as.numeric(logLik(fit)))
add("sd_residual", "additive", "", fit$sigma)
add("sd_subject", "additive", "", as.numeric(VarCorr(fit)[1, "StdDev"]))

forms <- list("additive" = dr ~ vowel + direction + speed,
              "two-way" = dr ~ (vowel + direction + speed)^2,
              "all interactions" = dr ~ vowel * direction * speed)
for (m in names(forms)) {
  f <- lme(forms[[m]], random = ~ 1 | subject, data = d, method = "ML", control = ctrl)
  add("ml_logLik", m, "", as.numeric(logLik(f)))
  add("AIC", m, "", AIC(f))
  add("BIC", m, "", BIC(f))
  fr <- lme(forms[[m]], random = ~ 1 | subject, data = d, method = "REML", control = ctrl)
  add("reml_logLik", m, "", as.numeric(logLik(fr)))
}
# A subject-level (between-subject) covariate: nlme gives it groups - 1 - p_between df.
d$group <- as.numeric(d$subject %in% c("S1", "S2", "S3"))
fb <- lme(dr ~ vowel + direction + speed + group, random = ~ 1 | subject, data = d, method = "REML", control = ctrl)
tb <- summary(fb)$tTable
for (k in seq_len(nrow(tb))) {
  term <- c("intercept", "vowel", "direction", "speed", "group")[k]
  add("estimate", "between", term, tb[k, "Value"])
  add("std_error", "between", term, tb[k, "Std.Error"])
  add("df", "between", term, tb[k, "DF"])
}
write.csv(out, args[2], row.names = FALSE)
print(summary(fit))
print(out)
