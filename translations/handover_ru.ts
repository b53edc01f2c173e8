<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="ru_RU" sourcelanguage="en">
<context>
    <name>Announcement</name>
    <message>
        <source>Please hold the object out to me.</source>
        <translation>Пожалуйста, протяните мне предмет.</translation>
    </message>
    <message>
        <source>I see it. Please keep your hand still.</source>
        <translation>Я его вижу. Пожалуйста, держите руку неподвижно.</translation>
    </message>
    <message>
        <source>I have it. You can let go.</source>
        <translation>Я его держу. Можете отпустить.</translation>
    </message>
    <message>
        <source>Thank you. I am putting it away.</source>
        <translation>Спасибо. Я убираю его на место.</translation>
    </message>
    <message>
        <source>I am looking for the object.</source>
        <translation>Я ищу предмет.</translation>
    </message>
    <message>
        <source>I have the object. I am bringing it to you.</source>
        <translation>Предмет у меня. Я несу его вам.</translation>
    </message>
    <message>
        <source>Please hold out your open hand.</source>
        <translation>Пожалуйста, протяните открытую ладонь.</translation>
    </message>
    <message>
        <source>I see your hand. Please keep it still.</source>
        <translation>Я вижу вашу руку. Пожалуйста, держите её неподвижно.</translation>
    </message>
    <message>
        <source>Here it is. Please take it.</source>
        <translation>Вот, пожалуйста. Возьмите его.</translation>
    </message>
    <message>
        <source>I am going back to my place.</source>
        <translation>Я возвращаюсь на своё место.</translation>
    </message>
    <message>
        <source>Done.</source>
        <translation>Готово.</translation>
    </message>
    <message>
        <source>Let me try again.</source>
        <translation>Попробую ещё раз.</translation>
    </message>
    <message>
        <source>Stop. You are too close to me. I am moving back.</source>
        <translation>Стоп. Вы слишком близко ко мне. Я отодвигаюсь.</translation>
    </message>
    <message>
        <source>Stop. Your fingers are where I would grip. I will not close.</source>
        <translation>Стоп. Ваши пальцы в месте захвата. Я не буду сжимать.</translation>
    </message>
    <message>
        <source>Stop. I touched something. I am moving back.</source>
        <translation>Стоп. Я что-то задел. Я отодвигаюсь.</translation>
    </message>
    <message>
        <source>I cannot see you any more. I am stopping.</source>
        <translation>Я вас больше не вижу. Я останавливаюсь.</translation>
    </message>
    <message>
        <source>The connection to the robot is lost. Stopped.</source>
        <translation>Связь с роботом потеряна. Остановлено.</translation>
    </message>
    <message>
        <source>Emergency stop. The robot has stopped.</source>
        <translation>Аварийная остановка. Робот остановлен.</translation>
    </message>
    <message>
        <source>Cancelled. I am stopping.</source>
        <translation>Отменено. Я останавливаюсь.</translation>
    </message>
    <message>
        <source>This is taking too long. I am stopping.</source>
        <translation>Это длится слишком долго. Я останавливаюсь.</translation>
    </message>
    <message>
        <source>I could not hold the object. I am stopping.</source>
        <translation>Я не смог удержать предмет. Я останавливаюсь.</translation>
    </message>
    <message>
        <source>I cannot grip this object. I am stopping.</source>
        <translation>Я не могу взять этот предмет. Я останавливаюсь.</translation>
    </message>
    <message>
        <source>I cannot find it. I am stopping.</source>
        <translation>Я не могу это найти. Я останавливаюсь.</translation>
    </message>
</context>
<context>
    <name>ConsoleOptions</name>
    <message>
        <source>Operator console of the handover robot: hands objects to a person&apos;s hand and takes them from it. Runs on the embedded simulation by default.</source>
        <translation>Пульт оператора робота для передачи предметов: он подаёт предметы человеку в руку и забирает их у него. По умолчанию работает со встроенной симуляцией.</translation>
    </message>
</context>
<context>
    <name>Phase</name>
    <message>
        <source>raise</source>
        <translation>Подъём руки</translation>
    </message>
    <message>
        <source>find-object</source>
        <translation>Поиск предмета</translation>
    </message>
    <message>
        <source>close</source>
        <translation>Захват</translation>
    </message>
    <message>
        <source>lift</source>
        <translation>Подъём</translation>
    </message>
    <message>
        <source>release</source>
        <translation>Отпускание</translation>
    </message>
    <message>
        <source>home</source>
        <translation>В исходное</translation>
    </message>
    <message>
        <source>over-object</source>
        <translation>Над предметом</translation>
    </message>
    <message>
        <source>touch-object</source>
        <translation>Касание предмета</translation>
    </message>
    <message>
        <source>to-object</source>
        <translation>К предмету</translation>
    </message>
    <message>
        <source>approach-object</source>
        <translation>Подвод к предмету</translation>
    </message>
    <message>
        <source>to-human</source>
        <translation>К человеку</translation>
    </message>
    <message>
        <source>find-hand</source>
        <translation>Поиск руки</translation>
    </message>
    <message>
        <source>track-hand</source>
        <translation>Слежение за рукой</translation>
    </message>
    <message>
        <source>over-palm</source>
        <translation>Над ладонью</translation>
    </message>
    <message>
        <source>onto-palm</source>
        <translation>На ладонь</translation>
    </message>
    <message>
        <source>wait-take</source>
        <translation>Ждём, пока возьмут</translation>
    </message>
    <message>
        <source>back-off</source>
        <translation>Отход</translation>
    </message>
    <message>
        <source>track-object</source>
        <translation>Слежение за предметом</translation>
    </message>
    <message>
        <source>approach</source>
        <translation>Сближение</translation>
    </message>
    <message>
        <source>wait-release</source>
        <translation>Ждём, пока отпустят</translation>
    </message>
    <message>
        <source>carry</source>
        <translation>Перенос</translation>
    </message>
    <message>
        <source>put-down</source>
        <translation>Постановка</translation>
    </message>
    <message>
        <source>clear</source>
        <translation>Отвод</translation>
    </message>
    <message>
        <source>stop</source>
        <translation>Остановка</translation>
    </message>
    <message>
        <source>let-go</source>
        <translation>Разжатие</translation>
    </message>
    <message>
        <source>back-away</source>
        <translation>Отход назад</translation>
    </message>
    <message>
        <source>idle</source>
        <translation>Готов</translation>
    </message>
    <message>
        <source>done</source>
        <translation>Выполнено</translation>
    </message>
    <message>
        <source>failed</source>
        <translation>Неудача</translation>
    </message>
</context>
<context>
    <name>handover::console::CameraPane</name>
    <message>
        <source>no image</source>
        <translation>нет изображения</translation>
    </message>
    <message>
        <source>%1  %2 fps</source>
        <translation>%1  %2 fps</translation>
    </message>
</context>
<context>
    <name>handover::console::ConnectionPane</name>
    <message>
        <source>Embedded simulation</source>
        <translation>Встроенная симуляция</translation>
    </message>
    <message>
        <source>Scenario</source>
        <translation>Сценарий</translation>
    </message>
    <message>
        <source>scenario&apos;s</source>
        <translation>из сценария</translation>
    </message>
    <message>
        <source>The simulation&apos;s random seed; the lowest value uses the scenario&apos;s</source>
        <translation>Зерно случайных чисел симуляции; наименьшее значение берёт зерно из сценария</translation>
    </message>
    <message>
        <source>Seed</source>
        <translation>Зерно</translation>
    </message>
    <message>
        <source>Vision (cameras)</source>
        <translation>Зрение (камеры)</translation>
    </message>
    <message>
        <source>Ground truth (simulator)</source>
        <translation>Истинные данные (симулятор)</translation>
    </message>
    <message>
        <source>Perception</source>
        <translation>Восприятие</translation>
    </message>
    <message>
        <source>Real time (×1)</source>
        <translation>Реальное время (×1)</translation>
    </message>
    <message>
        <source>×2</source>
        <translation>×2</translation>
    </message>
    <message>
        <source>×5</source>
        <translation>×5</translation>
    </message>
    <message>
        <source>As fast as possible</source>
        <translation>Как можно быстрее</translation>
    </message>
    <message>
        <source>Speed</source>
        <translation>Скорость</translation>
    </message>
    <message>
        <source>Robot over TCP</source>
        <translation>Робот по TCP</translation>
    </message>
    <message>
        <source>Host</source>
        <translation>Хост</translation>
    </message>
    <message>
        <source>Port</source>
        <translation>Порт</translation>
    </message>
    <message>
        <source>A real robot over TCP arrives in a later version.</source>
        <translation>Настоящий робот по TCP появится в одной из следующих версий.</translation>
    </message>
    <message>
        <source>No scenario found in the resources.</source>
        <translation>В ресурсах не найдено ни одного сценария.</translation>
    </message>
    <message>
        <source>%1, object %2, seed %3; expected: %4</source>
        <translation>%1, предмет %2, зерно %3; ожидается: %4</translation>
    </message>
    <message>
        <source>%1
%2</source>
        <translation>%1
%2</translation>
    </message>
    <message>
        <source>scenario&apos;s (%1)</source>
        <translation>из сценария (%1)</translation>
    </message>
    <message>
        <source>Cannot read this scenario: %1</source>
        <translation>Не удаётся прочитать сценарий: %1</translation>
    </message>
    <message>
        <source>×%1</source>
        <translation>×%1</translation>
    </message>
</context>
<context>
    <name>handover::console::EngineSession</name>
    <message>
        <source>A task is already running: abort it first.</source>
        <translation>Задача уже выполняется: сначала прервите её.</translation>
    </message>
</context>
<context>
    <name>handover::console::ForcePlot</name>
    <message>
        <source>Fx</source>
        <translation>Fx</translation>
    </message>
    <message>
        <source>Fy</source>
        <translation>Fy</translation>
    </message>
    <message>
        <source>Fz</source>
        <translation>Fz</translation>
    </message>
    <message>
        <source>|F|</source>
        <translation>|F|</translation>
    </message>
    <message>
        <source>Tx</source>
        <translation>Tx</translation>
    </message>
    <message>
        <source>Ty</source>
        <translation>Ty</translation>
    </message>
    <message>
        <source>Tz</source>
        <translation>Tz</translation>
    </message>
    <message>
        <source>force (N)</source>
        <translation>сила (N)</translation>
    </message>
    <message>
        <source>torque (N m)</source>
        <translation>момент (N m)</translation>
    </message>
    <message>
        <source>close trigger %1 N</source>
        <translation>порог захвата %1 N</translation>
    </message>
    <message>
        <source>SF_force limit %1 N</source>
        <translation>предел SF_force %1 N</translation>
    </message>
    <message>
        <source>Show torques</source>
        <translation>Показать моменты</translation>
    </message>
</context>
<context>
    <name>handover::console::LogModel</name>
    <message>
        <source>info</source>
        <translation>инфо</translation>
    </message>
    <message>
        <source>warning</source>
        <translation>предупреждение</translation>
    </message>
    <message>
        <source>error</source>
        <translation>ошибка</translation>
    </message>
    <message>
        <source>Time (s)</source>
        <translation>Время (s)</translation>
    </message>
    <message>
        <source>Severity</source>
        <translation>Важность</translation>
    </message>
    <message>
        <source>Phase</source>
        <translation>Фаза</translation>
    </message>
    <message>
        <source>Event</source>
        <translation>Событие</translation>
    </message>
</context>
<context>
    <name>handover::console::LogPane</name>
    <message>
        <source>All</source>
        <translation>Все</translation>
    </message>
    <message>
        <source>Warnings and errors</source>
        <translation>Предупреждения и ошибки</translation>
    </message>
    <message>
        <source>Errors only</source>
        <translation>Только ошибки</translation>
    </message>
    <message>
        <source>Filter</source>
        <translation>Фильтр</translation>
    </message>
    <message>
        <source>Severity</source>
        <translation>Важность</translation>
    </message>
    <message>
        <source>entered %1</source>
        <translation>начата фаза %1</translation>
    </message>
    <message>
        <source>says: %1</source>
        <translation>говорит: %1</translation>
    </message>
    <message>
        <source>safety: %1</source>
        <translation>безопасность: %1</translation>
    </message>
</context>
<context>
    <name>handover::console::MainWindow</name>
    <message>
        <source>Ready</source>
        <translation>Готов</translation>
    </message>
    <message>
        <source>Running</source>
        <translation>Выполняется</translation>
    </message>
    <message>
        <source>Paused</source>
        <translation>Пауза</translation>
    </message>
    <message>
        <source>Finished</source>
        <translation>Завершено</translation>
    </message>
    <message>
        <source>Handover console</source>
        <translation>Консоль передачи предметов</translation>
    </message>
    <message>
        <source>Eye-in-hand RGB</source>
        <translation>Камера на руке: RGB</translation>
    </message>
    <message>
        <source>Eye-in-hand depth</source>
        <translation>Камера на руке: глубина</translation>
    </message>
    <message>
        <source>Processed</source>
        <translation>Обработка</translation>
    </message>
    <message>
        <source>Overview camera</source>
        <translation>Обзорная камера</translation>
    </message>
    <message>
        <source>The overview camera exists in the simulation only</source>
        <translation>Обзорная камера есть только в симуляции</translation>
    </message>
    <message>
        <source>Task</source>
        <translation>Задача</translation>
    </message>
    <message>
        <source>Connection</source>
        <translation>Подключение</translation>
    </message>
    <message>
        <source>Parameters</source>
        <translation>Параметры</translation>
    </message>
    <message>
        <source>Tracking error</source>
        <translation>Ошибка слежения</translation>
    </message>
    <message>
        <source>Force / torque</source>
        <translation>Сила / момент</translation>
    </message>
    <message>
        <source>Log</source>
        <translation>Журнал</translation>
    </message>
    <message>
        <source>Operator</source>
        <translation>Оператор</translation>
    </message>
    <message>
        <source>EMERGENCY STOP</source>
        <translation>АВАРИЙНЫЙ СТОП</translation>
    </message>
    <message>
        <source>Stop the robot at once (Esc, F12)</source>
        <translation>Немедленно остановить робота (Esc, F12)</translation>
    </message>
    <message>
        <source>&amp;Task</source>
        <translation>&amp;Задача</translation>
    </message>
    <message>
        <source>&amp;Quit</source>
        <translation>В&amp;ыход</translation>
    </message>
    <message>
        <source>&amp;View</source>
        <translation>&amp;Вид</translation>
    </message>
    <message>
        <source>V&amp;oice</source>
        <translation>&amp;Голос</translation>
    </message>
    <message>
        <source>&amp;Mute</source>
        <translation>&amp;Без звука</translation>
    </message>
    <message>
        <source>Mute the robot&apos;s voice (Ctrl+M)</source>
        <translation>Выключить голос робота (Ctrl+M)</translation>
    </message>
    <message>
        <source>The voice speaks %1 now; the window follows at the next start.</source>
        <translation>Язык голоса теперь: %1; окно переключится при следующем запуске.</translation>
    </message>
    <message>
        <source>Cannot start: %1</source>
        <translation>Запуск невозможен: %1</translation>
    </message>
    <message>
        <source>A task is already running: pause or abort it first.</source>
        <translation>Задача уже выполняется: сначала приостановите или прервите её.</translation>
    </message>
    <message>
        <source>Emergency stop: the robot was stopped.</source>
        <translation>Аварийная остановка: робот остановлен.</translation>
    </message>
    <message>
        <source>Done in %1 s.</source>
        <translation>Выполнено за %1 s.</translation>
    </message>
    <message>
        <source>The task ended: %1 — %2</source>
        <translation>Задача завершена: %1 — %2</translation>
    </message>
</context>
<context>
    <name>handover::console::ParametersPane</name>
    <message>
        <source>Parameter</source>
        <translation>Параметр</translation>
    </message>
    <message>
        <source>Value</source>
        <translation>Значение</translation>
    </message>
    <message>
        <source>Task</source>
        <translation>Задача</translation>
    </message>
    <message>
        <source>Phase</source>
        <translation>Фаза</translation>
    </message>
    <message>
        <source>Time (s)</source>
        <translation>Время (s)</translation>
    </message>
    <message>
        <source>Vision</source>
        <translation>Зрение</translation>
    </message>
    <message>
        <source>Vision status</source>
        <translation>Состояние зрения</translation>
    </message>
    <message>
        <source>time_dif (ms)</source>
        <translation>time_dif (ms)</translation>
    </message>
    <message>
        <source>Target seen</source>
        <translation>Цель видна</translation>
    </message>
    <message>
        <source>Target in image (px)</source>
        <translation>Цель на изображении (px)</translation>
    </message>
    <message>
        <source>Target, camera (mm)</source>
        <translation>Цель, камера (mm)</translation>
    </message>
    <message>
        <source>Target, world (mm)</source>
        <translation>Цель, мир (mm)</translation>
    </message>
    <message>
        <source>Hand in image (px)</source>
        <translation>Рука на изображении (px)</translation>
    </message>
    <message>
        <source>Hand, world (mm)</source>
        <translation>Рука, мир (mm)</translation>
    </message>
    <message>
        <source>Graspable</source>
        <translation>Можно взять</translation>
    </message>
    <message>
        <source>Object width (mm)</source>
        <translation>Ширина предмета (mm)</translation>
    </message>
    <message>
        <source>Tracking</source>
        <translation>Слежение</translation>
    </message>
    <message>
        <source>Step zone</source>
        <translation>Зона ступени</translation>
    </message>
    <message>
        <source>Visual error x, y (mm)</source>
        <translation>Визуальная ошибка x, y (mm)</translation>
    </message>
    <message>
        <source>Speed scale</source>
        <translation>Масштаб скорости</translation>
    </message>
    <message>
        <source>Safety</source>
        <translation>Безопасность</translation>
    </message>
    <message>
        <source>SF_body</source>
        <translation>SF_body</translation>
    </message>
    <message>
        <source>SF_hand</source>
        <translation>SF_hand</translation>
    </message>
    <message>
        <source>SF_force</source>
        <translation>SF_force</translation>
    </message>
    <message>
        <source>Trip</source>
        <translation>Срабатывание</translation>
    </message>
    <message>
        <source>Reason</source>
        <translation>Причина</translation>
    </message>
    <message>
        <source>Body distance (mm)</source>
        <translation>Расстояние до тела (mm)</translation>
    </message>
    <message>
        <source>Force / limit (N)</source>
        <translation>Сила / предел (N)</translation>
    </message>
    <message>
        <source>Closing forbidden</source>
        <translation>Сжатие запрещено</translation>
    </message>
    <message>
        <source>Robot</source>
        <translation>Робот</translation>
    </message>
    <message>
        <source>TCP (mm / deg)</source>
        <translation>TCP (mm / град)</translation>
    </message>
    <message>
        <source>Grip width (mm)</source>
        <translation>Раскрытие захвата (mm)</translation>
    </message>
    <message>
        <source>Grip force (N)</source>
        <translation>Сила захвата (N)</translation>
    </message>
    <message>
        <source>yes</source>
        <translation>да</translation>
    </message>
    <message>
        <source>no</source>
        <translation>нет</translation>
    </message>
    <message>
        <source>unknown</source>
        <translation>неизвестно</translation>
    </message>
    <message>
        <source>%1 / %2</source>
        <translation>%1 / %2</translation>
    </message>
</context>
<context>
    <name>handover::console::PhaseStrip</name>
    <message>
        <source>To the human</source>
        <translation>Человеку</translation>
    </message>
    <message>
        <source>From the human</source>
        <translation>От человека</translation>
    </message>
    <message>
        <source>Safe end</source>
        <translation>Безопасное завершение</translation>
    </message>
    <message>
        <source>#</source>
        <translation>№</translation>
    </message>
    <message>
        <source>Phase</source>
        <translation>Фаза</translation>
    </message>
    <message>
        <source>Start (s)</source>
        <translation>Начало (s)</translation>
    </message>
    <message>
        <source>Duration (s)</source>
        <translation>Длит. (s)</translation>
    </message>
    <message>
        <source>Note</source>
        <translation>Примечание</translation>
    </message>
    <message>
        <source>running</source>
        <translation>идёт</translation>
    </message>
    <message>
        <source>retry</source>
        <translation>повтор</translation>
    </message>
    <message>
        <source>Succeeded after %1 s</source>
        <translation>Успешно за %1 s</translation>
    </message>
    <message>
        <source>Failed after %1 s</source>
        <translation>Неудача через %1 s</translation>
    </message>
    <message>
        <source>Failed after %1 s: %2</source>
        <translation>Неудача через %1 s: %2</translation>
    </message>
    <message>
        <source>✓ %1</source>
        <translation>✓ %1</translation>
    </message>
    <message>
        <source>✗ %1</source>
        <translation>✗ %1</translation>
    </message>
</context>
<context>
    <name>handover::console::PlotWidget</name>
    <message>
        <source>time (s)</source>
        <translation>время (s)</translation>
    </message>
</context>
<context>
    <name>handover::console::ProcessedView</name>
    <message>
        <source>graspable</source>
        <translation>можно взять</translation>
    </message>
    <message>
        <source>not graspable</source>
        <translation>нельзя взять</translation>
    </message>
    <message>
        <source>%1 (ID %2)</source>
        <translation>%1 (ID %2)</translation>
    </message>
    <message>
        <source>hand</source>
        <translation>рука</translation>
    </message>
    <message>
        <source>nothing perceived yet</source>
        <translation>пока ничего не обнаружено</translation>
    </message>
    <message>
        <source>%1: %2</source>
        <translation>%1: %2</translation>
    </message>
</context>
<context>
    <name>handover::console::TaskPanel</name>
    <message>
        <source>Task</source>
        <translation>Задача</translation>
    </message>
    <message>
        <source>To the human (bring an object)</source>
        <translation>Человеку (принести предмет)</translation>
    </message>
    <message>
        <source>From the human (take it, put it down)</source>
        <translation>От человека (взять и поставить)</translation>
    </message>
    <message>
        <source>Object</source>
        <translation>Предмет</translation>
    </message>
    <message>
        <source>Search by ID or name</source>
        <translation>Поиск по ID или названию</translation>
    </message>
    <message>
        <source>Scenario&apos;s object</source>
        <translation>Предмет из сценария</translation>
    </message>
    <message>
        <source>Use the object the scenario names</source>
        <translation>Использовать предмет, указанный в сценарии</translation>
    </message>
    <message>
        <source>Target place</source>
        <translation>Место назначения</translation>
    </message>
    <message>
        <source>Scenario&apos;s place</source>
        <translation>Место из сценария</translation>
    </message>
    <message>
        <source>Use the place the scenario names</source>
        <translation>Использовать место, указанное в сценарии</translation>
    </message>
    <message>
        <source>Start</source>
        <translation>Старт</translation>
    </message>
    <message>
        <source>Start the chosen task (F5)</source>
        <translation>Запустить выбранную задачу (F5)</translation>
    </message>
    <message>
        <source>Pause</source>
        <translation>Пауза</translation>
    </message>
    <message>
        <source>Pause or resume the episode (F6)</source>
        <translation>Приостановить или продолжить эпизод (F6)</translation>
    </message>
    <message>
        <source>Abort</source>
        <translation>Прервать</translation>
    </message>
    <message>
        <source>Abort the episode: the robot ends safely and goes home (F8)</source>
        <translation>Прервать эпизод: робот безопасно завершит работу и вернётся в исходное положение (F8)</translation>
    </message>
    <message>
        <source>Size (mm)</source>
        <translation>Размер (mm)</translation>
    </message>
    <message>
        <source>Mass (g)</source>
        <translation>Масса (g)</translation>
    </message>
    <message>
        <source>Graspable</source>
        <translation>Захват</translation>
    </message>
    <message>
        <source>Textured: found by its features (SIFT)</source>
        <translation>С текстурой: находится по признакам (SIFT)</translation>
    </message>
    <message>
        <source>Plain: found by its colour</source>
        <translation>Однотонный: находится по цвету</translation>
    </message>
    <message>
        <source>⌀%1 × %2</source>
        <translation>⌀%1 × %2</translation>
    </message>
    <message>
        <source>%1 × %2 × %3</source>
        <translation>%1 × %2 × %3</translation>
    </message>
    <message>
        <source>yes</source>
        <translation>да</translation>
    </message>
    <message>
        <source>no: %1 mm wide</source>
        <translation>нет: шир. %1 mm</translation>
    </message>
    <message>
        <source>Narrowest horizontal extent %1 mm; the open gripper takes up to %2 mm</source>
        <translation>Наименьший горизонтальный размер %1 mm; открытый захват берёт до %2 mm</translation>
    </message>
    <message>
        <source>ID</source>
        <translation>ID</translation>
    </message>
    <message>
        <source>Name</source>
        <translation>Название</translation>
    </message>
    <message>
        <source>Position (mm)</source>
        <translation>Положение (mm)</translation>
    </message>
    <message>
        <source>Description</source>
        <translation>Описание</translation>
    </message>
    <message>
        <source>%1, %2, %3</source>
        <translation>%1, %2, %3</translation>
    </message>
    <message>
        <source>no object &apos;%1&apos; in the object database</source>
        <translation>в базе предметов нет предмета «%1»</translation>
    </message>
    <message>
        <source>no place &apos;%1&apos; in the workcell</source>
        <translation>в рабочей ячейке нет места «%1»</translation>
    </message>
    <message>
        <source>unknown task &apos;%1&apos; (to-human or from-human)</source>
        <translation>неизвестная задача «%1» (to-human или from-human)</translation>
    </message>
    <message>
        <source>Resume</source>
        <translation>Продолжить</translation>
    </message>
    <message>
        <source>the scenario&apos;s object</source>
        <translation>предмет из сценария</translation>
    </message>
    <message>
        <source>the scenario&apos;s place</source>
        <translation>место из сценария</translation>
    </message>
    <message>
        <source>Start brings %1 to the human.</source>
        <translation>«Старт» принесёт %1 человеку.</translation>
    </message>
    <message>
        <source>Start takes %1 from the human and puts it on %2.</source>
        <translation>«Старт» возьмёт %1 у человека и поставит на %2.</translation>
    </message>
</context>
<context>
    <name>handover::console::TrackingErrorPlot</name>
    <message>
        <source>error x</source>
        <translation>ошибка x</translation>
    </message>
    <message>
        <source>error y</source>
        <translation>ошибка y</translation>
    </message>
    <message>
        <source>tcp speed</source>
        <translation>скорость TCP</translation>
    </message>
    <message>
        <source>visual error (mm)</source>
        <translation>ошибка (mm)</translation>
    </message>
    <message>
        <source>tcp speed (mm/s)</source>
        <translation>скорость TCP (mm/s)</translation>
    </message>
    <message>
        <source>zone %1</source>
        <translation>зона %1</translation>
    </message>
</context>
</TS>
